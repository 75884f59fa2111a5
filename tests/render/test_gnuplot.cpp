// Figures through gnuplot: a figure appears complete with its script beside it, the same data
// give the same bytes, and a failing script leaves no image behind.
#include "core/errors.hpp"
#include "render/csv_table.hpp"
#include "render/figures.hpp"
#include "render/gnuplot.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

TEST(Gnuplot, CurvesFigureIsRepeatable) {
  ASSERT_TRUE(gnuplot_available());
  test::TempDir dir;
  write_csv(dir.file("d.csv"), {{"t", "v"}, {{0, 1}, {1e-6, 2}, {2e-6, NAN}, {3e-6, 4}}});
  const CurvePanel panel{"t", "x", "y", false, {{"v", "d.csv", 1, 2, 1e6, 1, false}}};
  draw_curves(dir.path(), "a.png", {panel}, 1);
  const std::string first = test::read_file(dir.file("a.png"));
  draw_curves(dir.path(), "a.png", {panel}, 1);
  EXPECT_EQ(test::read_file(dir.file("a.png")), first);
  EXPECT_EQ(first.substr(1, 3), "PNG");
  EXPECT_EQ(test::list_files(dir.path()), (std::vector<std::string>{"a.gp", "a.png", "d.csv"}));
}

// Fourteen lines, fourteen looks: the seven colours solid, then dashed (the conventions' and
// the audit's figures have more than seven curves; gnuplot's own eighth colour repeated one).
TEST(Gnuplot, LinesPastSevenAreDashed) {
  test::TempDir dir;
  write_csv(dir.file("d.csv"), {{"t", "v"}, {{0, 1}, {1e-6, 2}}});
  std::vector<CurveSeries> lines;
  for (int k = 0; k < 9; ++k) lines.push_back({"v" + std::to_string(k), "d.csv", 1, 2, 1e6, 1, false});
  draw_curves(dir.path(), "a.png", {CurvePanel{"t", "x", "y", false, lines}}, 1);
  const std::string script = test::read_file(dir.file("a.gp"));
  EXPECT_NE(script.find("set linetype 1 lc rgb '#0072B2' lw 2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("set linetype 8 lc rgb '#0072B2' lw 2 dt 2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("set linetype cycle 14"), std::string::npos) << script;
}

TEST(Gnuplot, FailingScriptLeavesNoImage) {
  test::TempDir dir;
  EXPECT_THROW(run_gnuplot("set output brittle_output\nplot 'missing.csv'\n", dir.path(), "bad.png"), RunFailure);
  EXPECT_EQ(test::list_files(dir.path()), std::vector<std::string>{"bad.gp"});  // the script stays, to debug it
}

TEST(CsvTable, MissingValuesAreEmptyCells) {
  EXPECT_EQ(csv_text({{"a", "b"}, {{1, NAN}, {0.1, 2.5e-15}}}), "a,b\n1,\n0.1,2.5e-15\n");
}

}  // namespace
}  // namespace brittle
