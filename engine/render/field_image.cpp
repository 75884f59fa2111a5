#include "render/field_image.hpp"

#include "core/errors.hpp"

namespace brittle {

RgbImage field_image(const GridShape& g, const std::vector<double>& values, const ColourScale& scale) {
  if (values.size() != size_t(g.nodes()))
    throw RunFailure("field has " + std::to_string(values.size()) + " values for a grid of " +
                     std::to_string(g.nodes()) + " nodes");
  RgbImage image(g.nx, g.ny);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) image.set(i, g.ny - 1 - j, scale.map->rgb(scale.position(values[g.index(i, j)])));
  return image;
}

}  // namespace brittle
