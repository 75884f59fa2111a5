#include "discretization/stencil.hpp"

#include <cmath>

namespace brittle {

int stencil_radius(double horizon_factor) { return static_cast<int>(std::floor(horizon_factor)); }

double rows_crossing_an_edge(const std::vector<Offset>& search) {
  const std::size_t half = search.size() / 2;  // the forward slots: dj > 0, or dj == 0 and di > 0
  double rows = 0;
  for (std::size_t k = half; k < search.size(); ++k) rows += search[k].dj;
  return half == 0 ? 0.0 : rows / double(search.size() - half);
}

std::vector<Offset> search_order_stencil(double horizon_factor) {
  const int r = stencil_radius(horizon_factor);
  const double m2 = horizon_factor * horizon_factor;
  std::vector<Offset> out;
  for (int dj = -r; dj <= r; ++dj)
    for (int di = -r; di <= r; ++di)
      if ((di != 0 || dj != 0) && double(di * di + dj * dj) <= m2) out.push_back({di, dj});
  return out;
}

std::vector<Offset> mirrored_stencil(const std::vector<Offset>& search) {
  std::vector<Offset> out = search;
  for (auto& o : out) o.dj = -o.dj;
  return out;
}

int stencil_index(const std::vector<Offset>& search, int di, int dj) {
  for (size_t k = 0; k < search.size(); ++k)
    if (search[k].di == di && search[k].dj == dj) return int(k);
  return -1;
}

}  // namespace brittle
