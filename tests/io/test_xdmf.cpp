// The XDMF sidecar names only datasets that exist in the HDF5 file, with the stated shapes.
#include "io/hdf5_file.hpp"
#include "run/runner.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace {

using namespace brittle;

TEST(Xdmf, EveryDatasetItNamesExistsWithTheStatedShape) {
  for (const char* scalar : {"double", "long double"}) {
    test::TempDir dir;
    auto scene = test::small_scene(41, 16, "view");
    scene["numerics"]["scalar"] = scalar;
    scene["time"]["end"] = 1e-6;
    scene["outputs"]["snapshots"] = {5e-7, 1e-6};
    scene["outputs"]["fields"] = {"damage", "displacement", "velocity", "energy_density"};
    run_scene(test::load(scene), {dir.path(), 1, true, false});
    std::ifstream in(dir.file("view.xmf"));
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = text.str();
    H5File file(dir.file("view.h5"), H5File::Mode::ReadOnly);
    const std::regex item(R"re(<DataItem Format="HDF" NumberType="Float" Precision="(\d)" Dimensions="([0-9 ]+)">([^:<]+):([^<]+)</DataItem>)re");
    int items = 0;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it) {
      const auto& m = *it;
      EXPECT_EQ(m[3].str(), "view.h5");
      ASSERT_TRUE(file.exists(m[4].str())) << m[4].str();
      std::vector<hsize_t> dims;
      std::istringstream d(m[2].str());
      for (hsize_t v; d >> v;) dims.push_back(v);
      EXPECT_EQ(file.shape(m[4].str()), dims) << m[4].str();
      ++items;
    }
    // 2 snapshots x (2 geometry + 4 fields)
    EXPECT_EQ(items, 12) << xml;
    EXPECT_EQ(std::count(xml.begin(), xml.end(), '\n') > 10, true);
    EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(xml.find("<Time Value=\"9.9999999999999995e-07\"/>"), std::string::npos) << xml;
  }
}

TEST(Hdf5File, Float128RoundTripsExactly) {
  test::TempDir dir;
  const std::vector<float128> values{float128(1) / 3, -float128(2) / 7, std::numeric_limits<float128>::min(),
                                     std::numeric_limits<float128>::max(), float128(0)};
  {
    H5File f(dir.file("q.h5"), H5File::Mode::Create);
    f.write("/a/b", values, {values.size()});
    f.save(dir.file("q.h5"));
  }
  H5File f(dir.file("q.h5"), H5File::Mode::ReadOnly);
  const auto back = f.read<float128>("/a/b");
  ASSERT_EQ(back.size(), values.size());
  for (size_t k = 0; k < values.size(); ++k) EXPECT_TRUE(back[k] == values[k]) << k;
  // HDF5 converts the binary128 type to double on request (what h5dump and viewers do).
  const auto as_double = f.read<double>("/a/b");
  EXPECT_DOUBLE_EQ(as_double[0], 1.0 / 3);
}

}  // namespace
