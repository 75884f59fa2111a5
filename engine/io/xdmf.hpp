#pragma once
// XDMF sidecar: describes the snapshots in NAME.h5 as a time series on the grid, so ParaView
// and VisIt open a run directly.
#include <string>
#include <vector>

namespace brittle {

struct XdmfField {
  std::string name;     // shown in ParaView
  std::string dataset;  // path inside the HDF5 file
  int components = 1;   // 1: scalar, 2: vector (x, y)
  int precision = 8;    // bytes per value: 4 (float) or 8 (double)
};

struct XdmfSnapshot {
  double time = 0;
  std::vector<XdmfField> fields;
};

// `h5_name` is the HDF5 file's name relative to the .xmf file (they sit side by side).
// Geometry: the datasets /grid/x and /grid/y (double, ny x nx).
std::string xdmf_document(const std::string& h5_name, int nx, int ny, const std::vector<XdmfSnapshot>& snapshots);

}  // namespace brittle
