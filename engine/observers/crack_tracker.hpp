#pragma once
// Crack tips and branching points from a damage field (BENCHMARK.md, "Crack tips").
// Nodes with D >= threshold form the crack. Path lengths are measured along the damaged band
// from the pre-crack tip; a tip is a node no damaged node near it is farther along; a side
// branch counts as a lasting branch when it is at least min_branch_length long beyond the
// point where it leaves the branches already found (that point is its branching point).
#include "discretization/grid.hpp"

#include <vector>

namespace brittle {

struct CrackOptions {
  double threshold = 0.35;
  double min_branch_length = 0.004;  // m
  double neighbourhood = 0;          // m: radius of tip suppression and of branch merging (delta)
};

struct CrackTip {
  double x = 0, y = 0;      // m, symmetric frame
  double path_length = 0;   // m, along the crack from the pre-crack tip
};

struct CrackBranchPoint {
  double x = 0, y = 0;      // m, symmetric frame
};

struct CrackState {
  std::vector<CrackTip> tips;                  // one per lasting branch, longest first
  std::vector<CrackBranchPoint> branch_points; // where each lasting side branch leaves the others
  std::vector<CrackTip> attempts;              // tips of shorter side branches
  std::vector<CrackBranchPoint> attempt_points; // where each of them leaves the lasting branches
  int damaged_nodes = 0;                       // D >= threshold, anywhere on the plate
  double mirror_symmetry = 1;                  // fraction of damaged nodes whose mirror is damaged
};

CrackState find_crack(const GridShape& grid, const std::vector<double>& damage, const CrackOptions& options);

}  // namespace brittle
