#pragma once
// The family stencil of a uniform grid: the integer offsets (di, dj) of every node within the
// horizon, in the paper's search order. Membership is decided on the integer lattice
// (di^2 + dj^2 <= m^2), so round-off in coordinates can never change who is in a family.
#include "core/name_table.hpp"
#include <vector>

namespace brittle {

// The order in which a node visits its partners: the search order at every node, or the
// mirrored order (below) at the nodes below the crack line.
enum class FamilyOrder { Search, Mirrored };
inline const NameTable<FamilyOrder>& family_order_names() {
  static const NameTable<FamilyOrder> table = {{FamilyOrder::Search, "search"}, {FamilyOrder::Mirrored, "mirrored"}};
  return table;
}

struct Offset {
  int di = 0;
  int dj = 0;
};

// Largest |di| or |dj| in the stencil: floor(m).
int stencil_radius(double horizon_factor);

// The paper's search order (Fig. 3): a row-by-row scan of the stencil, dj = -r..r outer,
// di = -r..r inner. Every node uses these offsets in this order.
std::vector<Offset> search_order_stencil(double horizon_factor);

// Mirrored order for a node below the crack line: the search order with dj negated, so the
// k-th term of a node's sum is the mirror image of the k-th term of its mirror node's sum.
std::vector<Offset> mirrored_stencil(const std::vector<Offset>& search);

// Rows' worth of bonds crossing an edge between two ranges of rows (thread bands, a run's ranks):
// the mean dj over the forward half of a search-order stencil (1.67 at m = 4.01). The range
// above an edge also evaluates those bonds, so splits give it that many fewer rows.
double rows_crossing_an_edge(const std::vector<Offset>& search);

// Index of offset (di, dj) in the search-order stencil, or -1.
int stencil_index(const std::vector<Offset>& search, int di, int dj);

}  // namespace brittle
