#pragma once
// Fixed colour scales for maps. One table per scale, used twice: to colour the PNG pixels and
// to write the gnuplot palette of the colour bar beside them, so the bar cannot disagree with
// the picture. gnuplot's `set palette defined` interpolates linearly in RGB, and so does rgb().
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace brittle {

struct ColourStop {
  double at;                     // position on the scale, 0..1
  std::array<std::uint8_t, 3> rgb;
};

class ColourMap {
 public:
  ColourMap(std::string name, std::vector<ColourStop> stops);
  const std::string& name() const { return name_; }
  // Colour at t in [0, 1] (clamped; NaN maps to 0).
  std::array<std::uint8_t, 3> rgb(double t) const;
  // "set palette defined (0 '#rrggbb', ...)" for gnuplot.
  std::string gnuplot_palette() const;

 private:
  std::string name_;
  std::vector<ColourStop> stops_;
};

// Damage D in [0, 1]: pale (intact) to dark violet (every bond broken); reversed magma stops.
const ColourMap& damage_colours();
// Strain energy density on a log scale: viridis stops, dark (low) to yellow (high).
const ColourMap& energy_colours();

// A field value -> position on a colour map: linear on [lo, hi] or logarithmic (lo > 0).
struct ColourScale {
  const ColourMap* map = nullptr;
  double lo = 0, hi = 1;
  bool logarithmic = false;
  double position(double value) const;  // 0..1, clamped
};

}  // namespace brittle
