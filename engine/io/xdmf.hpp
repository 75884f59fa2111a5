#pragma once
// XDMF sidecar: describes the snapshots in NAME.h5 as a time series on the grid, so ParaView
// (its XDMF and XDMF3 readers) and VisIt open a run directly.
//
// What ParaView 5.11's readers were found to need (bench/notes.md, "XDMF readers"):
// - a 3DSMesh of 1 x ny x nx nodes with one interleaved XYZ geometry array: with a 2DSMesh the
//   XDMF reader cannot read any vector attribute, and the XDMF3 reader crashes on X_Y geometry
//   and drops every attribute with X_Y_Z;
// - every DataItem's Dimensions one leading 1 (the mesh's z extent) followed by the HDF5
//   dataset's own shape;
// - vectors with 3 components (WarpByVector asserts on 2; the two readers' JOIN functions
//   differ, so the z = 0 component is stored rather than composed);
// - NumberType="Float" with Precision 4 or 8: long double and binary128 datasets are not
//   readable, so wide runs point at double copies.
#include <string>
#include <vector>

namespace brittle {

struct XdmfField {
  std::string name;     // shown in ParaView
  std::string dataset;  // path inside the HDF5 file: (ny, nx), or (ny, nx, 3) for a vector
  int components = 1;   // 1: scalar, 3: vector (x, y, 0)
  int precision = 8;    // bytes per value: 4 (float) or 8 (double)
};

struct XdmfSnapshot {
  double time = 0;
  std::vector<XdmfField> fields;
};

// The node coordinates as the readers want them: (ny, nx, 3) double, z = 0.
inline const char* xdmf_geometry_dataset() { return "/grid/xyz"; }

// A 2-component field stored (ny, nx, 2) as the (ny, nx, 3) copy the readers need (z = 0).
template <class T> std::vector<T> with_zero_z(const std::vector<T>& xy) {
  std::vector<T> xyz;
  xyz.reserve(xy.size() / 2 * 3);
  for (size_t k = 0; k + 1 < xy.size(); k += 2) xyz.insert(xyz.end(), {xy[k], xy[k + 1], T(0)});
  return xyz;
}

// `h5_name` is the HDF5 file's name relative to the .xmf file (they sit side by side).
std::string xdmf_document(const std::string& h5_name, int nx, int ny, const std::vector<XdmfSnapshot>& snapshots);

}  // namespace brittle
