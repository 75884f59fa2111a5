// The XDMF sidecar: what ParaView's readers need, checked without ParaView.
#include "io/hdf5_file.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

namespace {

using namespace brittle;

const char* const kGeometry = "/grid/xyz";  // io/xdmf.hpp: xdmf_geometry_dataset()

// One run per scalar on a small grid, two snapshots, all four fields.
struct WrittenRun {
  test::TempDir dir;
  std::string xml;
};
WrittenRun written_run(const char* scalar) {
  WrittenRun run;
  auto scene = test::small_scene(41, 16, "view");
  scene["numerics"]["scalar"] = scalar;
  scene["time"]["end"] = 1e-6;
  scene["outputs"]["snapshots"] = {5e-7, 1e-6};
  scene["outputs"]["fields"] = {"damage", "displacement", "velocity", "energy_density"};
  run_scene(test::load(scene), {run.dir.path(), 1, true, false});
  run.xml = test::read_file(run.dir.file("view.xmf"));
  return run;
}

std::vector<hsize_t> numbers(const std::string& text) {
  std::vector<hsize_t> out;
  std::istringstream in(text);
  for (hsize_t v; in >> v;) out.push_back(v);
  return out;
}

// The HDF5 type of a dataset, as the readers see it: a native float or double, or neither.
int readable_precision(const std::string& h5, const std::string& dataset) {
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  const hid_t type = H5Dget_type(set);
  const int precision = H5Tequal(type, H5T_NATIVE_DOUBLE) > 0 ? 8 : H5Tequal(type, H5T_NATIVE_FLOAT) > 0 ? 4 : 0;
  H5Tclose(type);
  H5Dclose(set);
  H5Fclose(file);
  return precision;
}

// The rules ParaView 5.11's XDMF and XDMF3 readers were found to need (io/xdmf.hpp; checked
// with the readers themselves by `make test-clients`), so a regression fails without ParaView.
TEST(Xdmf, FollowsTheRulesTheParaViewReadersNeed) {
  for (const char* scalar : {"float", "double", "long double", "float128"}) {
    SCOPED_TRACE(scalar);
    const WrittenRun run = written_run(scalar);
    const std::string& xml = run.xml;
    H5File file(run.dir.file("view.h5"), H5File::Mode::ReadOnly);
    const int expected_precision = std::string(scalar) == "float" ? 4 : 8;
    const std::vector<hsize_t> nodes{1, 16, 41};  // the small scene's ny = 16, nx = 41 as a 1-node-thick 3D mesh
    const std::regex grid(R"re(<Grid Name="[^"]*" GridType="Uniform">([\s\S]*?)</Grid>)re");
    const std::regex topology(R"re(<Topology TopologyType="([^"]+)" Dimensions="([0-9 ]+)"/>)re");
    const std::regex geometry(R"re(<Geometry GeometryType="([^"]+)">\s*<DataItem)re");
    const std::regex attribute(R"re(<Attribute Name="([^"]+)" AttributeType="([^"]+)" Center="Node">\s*<DataItem ([^>]*)>([^<]*)</DataItem>\s*</Attribute>)re");
    const std::regex item(R"re(<DataItem Format="HDF" NumberType="([^"]+)" Precision="(\d+)" Dimensions="([0-9 ]+)">([^:<]+):([^<]+)</DataItem>)re");
    int grids = 0;
    for (auto g = std::sregex_iterator(xml.begin(), xml.end(), grid); g != std::sregex_iterator(); ++g, ++grids) {
      const std::string body = (*g)[1].str();
      std::smatch m;
      // A 3D structured mesh one node thick: 2DSMesh loses every vector in the XDMF reader.
      ASSERT_TRUE(std::regex_search(body, m, topology)) << body;
      EXPECT_EQ(m[1].str(), "3DSMesh");
      EXPECT_EQ(numbers(m[2].str()), nodes);
      // One interleaved XYZ array: the XDMF3 reader crashes on X_Y and drops attributes with X_Y_Z.
      ASSERT_TRUE(std::regex_search(body, m, geometry)) << body;
      EXPECT_EQ(m[1].str(), "XYZ");
      std::map<std::string, std::string> kinds;
      for (auto a = std::sregex_iterator(body.begin(), body.end(), attribute); a != std::sregex_iterator(); ++a)
        kinds[(*a)[1].str()] = (*a)[2].str();
      const std::map<std::string, std::string> wanted{
          {"damage", "Scalar"}, {"displacement", "Vector"}, {"velocity", "Vector"}, {"energy_density", "Scalar"}};
      EXPECT_EQ(kinds, wanted);
      int items = 0;
      for (auto i = std::sregex_iterator(body.begin(), body.end(), item); i != std::sregex_iterator(); ++i, ++items) {
        const auto& d = *i;
        const std::string dataset = d[5].str();
        SCOPED_TRACE(dataset);
        EXPECT_EQ(d[4].str(), "view.h5");
        ASSERT_TRUE(file.exists(dataset));
        // Dimensions: the mesh's z extent (1), then exactly the dataset's shape.
        std::vector<hsize_t> shape = file.shape(dataset);
        shape.insert(shape.begin(), 1);
        const std::vector<hsize_t> dims = numbers(d[3].str());
        EXPECT_EQ(dims, shape);
        // Scalars are ny x nx; vectors and the geometry carry 3 components (WarpByVector needs 3).
        ASSERT_GE(dims.size(), 3u);
        EXPECT_EQ(std::vector<hsize_t>(dims.begin(), dims.begin() + 3), nodes);
        EXPECT_TRUE(dims.size() == 3 || (dims.size() == 4 && dims[3] == 3)) << d[3].str();
        // A native float or double whose size the item states: no long double or binary128.
        EXPECT_EQ(d[1].str(), "Float");
        const int precision = std::stoi(d[2].str());
        EXPECT_EQ(readable_precision(run.dir.file("view.h5"), dataset), precision);
        if (dataset != kGeometry) {
          EXPECT_EQ(precision, expected_precision);
        }
      }
      EXPECT_EQ(items, 5) << body;  // geometry + 4 fields
    }
    EXPECT_EQ(grids, 2) << xml;
    EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(xml.find("<Time Value=\"9.9999999999999995e-07\"/>"), std::string::npos) << xml;
  }
}

// The viewer copies hold the run's values: the geometry is /grid/x, /grid/y with z = 0, and each
// vector's _xyz copy is its (x, y) pair (the _f64 copy for wider runs) with z = 0.
TEST(Xdmf, ViewerCopiesHoldTheRunsValues) {
  for (const char* scalar : {"double", "float128"}) {
    SCOPED_TRACE(scalar);
    const WrittenRun run = written_run(scalar);
    H5File file(run.dir.file("view.h5"), H5File::Mode::ReadOnly);
    const auto x = file.read<double>("/grid/x"), y = file.read<double>("/grid/y");
    const auto points = file.read<double>(kGeometry);
    ASSERT_EQ(points.size(), 3 * x.size());
    for (size_t n = 0; n < x.size(); ++n) {
      EXPECT_EQ(points[3 * n], x[n]);
      EXPECT_EQ(points[3 * n + 1], y[n]);
      EXPECT_EQ(points[3 * n + 2], 0.0);
    }
    const std::string suffix = std::string(scalar) == "double" ? "" : "_f64";
    for (const char* field : {"/snapshots/1/displacement", "/snapshots/1/velocity"}) {
      const auto xy = file.read<double>(field + suffix), xyz = file.read<double>(std::string(field) + "_xyz");
      ASSERT_EQ(xyz.size(), xy.size() / 2 * 3);
      double largest = 0;
      for (size_t n = 0; n < xy.size() / 2; ++n) {
        EXPECT_EQ(xyz[3 * n], xy[2 * n]);
        EXPECT_EQ(xyz[3 * n + 1], xy[2 * n + 1]);
        EXPECT_EQ(xyz[3 * n + 2], 0.0);
        largest = std::max(largest, std::abs(xy[2 * n + 1]));
      }
      EXPECT_GT(largest, 0.0) << field;  // the loaded plate has moved by 1 us: a copy of zeros would pass otherwise
    }
  }
}

}  // namespace
