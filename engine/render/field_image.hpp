#pragma once
// A nodal field on the plate -> an RGB image, one pixel per node, top row = largest y
// (so the PNG looks like the plate; gnuplot reads it with `flipy`).
#include "discretization/grid.hpp"
#include "render/colour_map.hpp"
#include "render/png_image.hpp"

#include <vector>

namespace brittle {

// `values` in node order (n = j nx + i), as written to /snapshots/<k>/<field>.
RgbImage field_image(const GridShape& grid, const std::vector<double>& values, const ColourScale& scale);

}  // namespace brittle
