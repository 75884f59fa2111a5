// PNG maps through libpng: pixels survive a round trip, the same pixels give the same bytes
// (reports/ is diffed in git), and a field is drawn with the top row at the largest y.
#include "core/errors.hpp"
#include "render/colour_map.hpp"
#include "render/field_image.hpp"
#include "render/png_image.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

namespace brittle {
namespace {

TEST(PngImage, RoundTripAndRepeatableBytes) {
  test::TempDir dir;
  RgbImage image(3, 2);
  image.set(0, 0, {255, 0, 0});
  image.set(2, 1, {1, 2, 3});
  write_png(dir.file("a.png"), image);
  write_png(dir.file("b.png"), image);
  const RgbImage back = read_png(dir.file("a.png"));
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_EQ(test::read_file(dir.file("a.png")), test::read_file(dir.file("b.png")));
  EXPECT_EQ(test::list_files(dir.path()), (std::vector<std::string>{"a.png", "b.png"}));  // no temporaries left
}

TEST(PngImage, UnwritablePathFailsCleanly) {
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", RgbImage(1, 1)), RunFailure);
}

TEST(ColourMap, EndsAndMiddleOfTheDamageScale) {
  const ColourMap& m = damage_colours();
  // The stops of colour_map.cpp: 0 -> #fcfdbf, 0.5 -> #de4968, 1 -> #3b0f70.
  EXPECT_EQ(m.rgb(0.0), (std::array<std::uint8_t, 3>{0xfc, 0xfd, 0xbf}));
  EXPECT_EQ(m.rgb(0.5), (std::array<std::uint8_t, 3>{0xde, 0x49, 0x68}));
  EXPECT_EQ(m.rgb(1.0), (std::array<std::uint8_t, 3>{0x3b, 0x0f, 0x70}));
  EXPECT_EQ(m.rgb(2.0), m.rgb(1.0));   // clamped
  EXPECT_EQ(m.rgb(NAN), m.rgb(0.0));
  // Halfway between 0.25 (#fe9f6d) and 0.5 (#de4968): the mean of each channel, rounded half
  // away from zero: (254 + 222) / 2 = 238, (159 + 73) / 2 = 116, (109 + 104) / 2 = 106.5 -> 107.
  EXPECT_EQ(m.rgb(0.375), (std::array<std::uint8_t, 3>{238, 116, 107}));
  EXPECT_EQ(m.gnuplot_palette().rfind("set palette defined (0 '#fcfdbf', 0.25 '#fe9f6d'", 0), 0u);
}

TEST(ColourScale, LinearAndLogarithmicPositions) {
  const ColourScale lin{&damage_colours(), 0, 1, false};
  EXPECT_DOUBLE_EQ(lin.position(0.25), 0.25);
  const ColourScale log{&energy_colours(), 1e2, 1e6, true};
  EXPECT_DOUBLE_EQ(log.position(1e4), 0.5);  // two of four decades
  EXPECT_DOUBLE_EQ(log.position(0.0), 0.0);  // zero is below any log scale
  EXPECT_DOUBLE_EQ(log.position(1e9), 1.0);
}

TEST(FieldImage, TopRowIsTheLargestY) {
  GridShape g;
  g.nx = 4;
  g.ny = 2;
  g.dx = 1;
  std::vector<double> field(8, 0.0);
  field[g.index(1, 1)] = 1.0;  // row j = 1 is the upper one (y > 0)
  const RgbImage image = field_image(g, field, {&damage_colours(), 0, 1, false});
  EXPECT_EQ(image.get(1, 0), damage_colours().rgb(1.0));
  EXPECT_EQ(image.get(1, 1), damage_colours().rgb(0.0));
}

}  // namespace
}  // namespace brittle
