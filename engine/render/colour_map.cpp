#include "render/colour_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace brittle {

ColourMap::ColourMap(std::string name, std::vector<ColourStop> stops) : name_(std::move(name)), stops_(std::move(stops)) {
  if (stops_.size() < 2 || stops_.front().at != 0.0 || stops_.back().at != 1.0)
    throw std::logic_error("colour map " + name_ + ": stops must run from 0 to 1");
}

std::array<std::uint8_t, 3> ColourMap::rgb(double t) const {
  if (!(t > 0)) return stops_.front().rgb;  // also NaN
  if (t >= 1) return stops_.back().rgb;
  size_t k = 1;
  while (stops_[k].at < t) ++k;
  const ColourStop& a = stops_[k - 1];
  const ColourStop& b = stops_[k];
  const double f = (t - a.at) / (b.at - a.at);
  std::array<std::uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(a.rgb[c] + f * (double(b.rgb[c]) - a.rgb[c])));
  return out;
}

std::string ColourMap::gnuplot_palette() const {
  std::string out = "set palette defined (";
  for (size_t k = 0; k < stops_.size(); ++k) {
    char item[40];
    std::snprintf(item, sizeof item, "%s%g '#%02x%02x%02x'", k ? ", " : "", stops_[k].at, stops_[k].rgb[0],
                  stops_[k].rgb[1], stops_[k].rgb[2]);
    out += item;
  }
  return out + ")";
}

const ColourMap& damage_colours() {
  static const ColourMap map("damage (reversed magma)", {{0.0, {0xfc, 0xfd, 0xbf}},
                                                         {0.25, {0xfe, 0x9f, 0x6d}},
                                                         {0.5, {0xde, 0x49, 0x68}},
                                                         {0.75, {0x8c, 0x29, 0x81}},
                                                         {1.0, {0x3b, 0x0f, 0x70}}});
  return map;
}

const ColourMap& energy_colours() {
  static const ColourMap map("energy density (viridis)", {{0.0, {0x44, 0x01, 0x54}},
                                                          {0.25, {0x3b, 0x52, 0x8b}},
                                                          {0.5, {0x21, 0x91, 0x8c}},
                                                          {0.75, {0x5e, 0xc9, 0x62}},
                                                          {1.0, {0xfd, 0xe7, 0x25}}});
  return map;
}

double ColourScale::position(double value) const {
  double t;
  if (logarithmic) {
    t = value > 0 ? (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : 0.0;
  } else {
    t = (value - lo) / (hi - lo);
  }
  return std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
}

}  // namespace brittle
