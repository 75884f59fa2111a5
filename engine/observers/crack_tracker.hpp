#pragma once
// Crack tips and branching points from a damage field (docs/problem.md, "Probes and measures").
// Nodes with D >= threshold form the crack. Path lengths are measured along the damaged band
// from the pre-crack tip; a tip is a node no damaged node near it is farther along; a side
// branch counts as a lasting branch when it is at least min_branch_length long beyond the
// point where it leaves the branches already found (that point is its branching point).
// Nodes within one horizon of the loaded top and bottom edges are left out: the edge rows tear
// off under high loads, and that is no crack.
// Each side branch also gets the angle it makes with the branch it leaves: a fork at a running
// tip leaves its stem at a few tens of degrees, a secondary crack grows out of a crack face at
// nearly a right angle (the paper's Sec. 4.2), so the angle tells the two apart.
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
  // Angle between the side branch's direction (its chord from one to three horizons out of
  // this point) and the direction of the branch it leaves, there (over two horizons), in
  // degrees from 0 to 90.
  double angle = 0;
};

struct CrackState {
  std::vector<CrackTip> tips;                  // one per lasting branch, longest first
  std::vector<CrackBranchPoint> branch_points; // where each lasting side branch leaves the others
  std::vector<CrackTip> attempts;              // tips of shorter side branches
  std::vector<CrackBranchPoint> attempt_points; // where each of them leaves the lasting branches
  int damaged_nodes = 0;                       // D >= threshold, outside the loaded-edge bands
  double mirror_symmetry = 1;                  // fraction of damaged nodes whose mirror is damaged
};

// Side branches leaving their parent at `min_angle` degrees or more: secondary cracks.
int secondary_crack_count(const CrackState& state, double min_angle);

CrackState find_crack(const GridShape& grid, const std::vector<double>& damage, const CrackOptions& options);

// The damage field find_crack reads, rebuilt from the nodes at or above the threshold alone (in
// any order): D = 1 there and 0 elsewhere. find_crack compares D with the threshold and reads
// nothing else of it, and the threshold lies in (0, 1] (the scene's
// outputs.crack.damage_threshold), so the crack is the same: what the ranks of a split run send
// rank 0 for a crack sample, instead of the plate.
std::vector<double> damage_field_of(const GridShape& grid, const std::vector<int>& damaged_nodes);

}  // namespace brittle
