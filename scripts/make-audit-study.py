#!/usr/bin/env python3
"""Writes studies/audit.json: the precision audit's run matrix, tables and figures.

The study file is the source of truth (brittle reads only it); this script exists because the
matrix (scalar x order x accumulator x frame, on two grids) is long to write by hand. Edit the
lists below and rerun: python3 scripts/make-audit-study.py > studies/audit.json
"""
import json

SCALARS = [("float", "float"), ("double", "double"), ("long double", "ldouble"), ("float128", "f128")]
ORDERS = ["search", "mirrored"]
ACCUMULATORS = ["plain", "kahan"]
FRAMES = [("symmetric", "sym"), ("biased", "biased")]
TABLE1_TIMES = [5e-6, 1e-5, 3e-5, 4e-5]
FULL_SNAPSHOTS = [5e-6, 1e-5, 3e-5, 4e-5, 4.6e-5]
GRIDS = {"m": (404, 162), "c": (203, 82)}

# float128 runs in software (about 250 ns per bond update against 0.5 for double): on 2 cores
# only these fit the 20-minute budget of `make audit`. Each one is the reference (same grid,
# order and frame) of the coarse runs; plain sums only (a float128 Kahan reference would differ
# from the plain one by float128 round-off, 1e-34, far below every error it measures).
# The mirrored symmetric one runs to 30 us, past the coarse grid's branching (about 25 us), to
# show that float128 stays mirrored to the bit through it too (to 46 us would add 4 minutes);
# the others stop at 10 us, the last time the error is measured.
F128 = {("c", "mirrored", "symmetric"): 3e-5, ("c", "search", "symmetric"): 1e-5,
        ("c", "search", "biased"): 1e-5, ("c", "mirrored", "biased"): 1e-5}


def name(grid, tag, order, acc, ftag):
    return f"{grid}-{tag}-{order}-{acc}-{ftag}"


runs, medium, coarse = [], [], []
for grid, (nx, ny) in GRIDS.items():
    for scalar, tag in SCALARS:
        for order in ORDERS:
            for acc in ACCUMULATORS:
                for frame, ftag in FRAMES:
                    sets = [f"numerics.scalar={scalar}", f"numerics.order={order}", f"numerics.accumulator={acc}",
                            f"grid.frame={frame}", f"grid.nx={nx}", f"grid.ny={ny}"]
                    end = 4.6e-5
                    if scalar == "float128":
                        if acc != "plain" or (grid, order, frame) not in F128:
                            continue
                        end = F128[(grid, order, frame)]
                    snaps = [t for t in FULL_SNAPSHOTS if t <= end * (1 + 1e-9)]
                    sets += [f"time.end={end:g}", "outputs.snapshots=[" + ",".join(f"{t:g}" for t in snaps) + "]"]
                    r = {"name": name(grid, tag, order, acc, ftag), "scene": "scenes/fig4a.json", "set": sets,
                         "label": f"{scalar}, {order}, {acc}, {frame}" + (", coarse" if grid == "c" else "")}
                    ref = (grid, order, frame)
                    if scalar != "float128" and ref in F128:
                        r["reference"] = name(grid, "f128", order, "plain", ftag)
                    runs.append(r)
                    (medium if grid == "m" else coarse).append((r["name"], scalar, order, acc, frame, end))

full_medium = [n for n, s, o, a, f, e in medium if e >= 4.6e-5]
full_coarse = [n for n, s, o, a, f, e in coarse if e >= 4.6e-5]
all_coarse = [n for n, *_ in coarse]
mirrored_sym = [n for n, s, o, a, f, e in medium + coarse if o == "mirrored" and f == "symmetric"]
mirrored_biased = [n for n, s, o, a, f, e in medium + coarse if o == "mirrored" and f == "biased"]
referenced = [r["name"] for r in runs if "reference" in r]

study = {
    "name": "audit",
    "order": 8,
    "title": "The precision audit: what breaks the mirror symmetry, and what accuracy costs in time",
    "description": (
        "The Table 1 / Fig. 4a scene (12 MPa, constant s0, probe pair at (0.03, +-0.01) m) for every combination of "
        "scalar (float, double, long double, float128), family order (search, mirrored), accumulator (plain, Kahan) and "
        "frame (symmetric, biased). One run per configuration to 46 us covers Table 1 (snapshots and probe samples at "
        "5, 10, 30, 40 us) and Fig. 4a/4b (46 us). Runs named m-* are on the paper's 404 x 162 grid, c-* on the coarse "
        "203 x 82 grid. What was cut, and why: float128 computes in software, about 500 times slower than double, so a "
        "404 x 162 float128 run to 46 us would take about 7 hours on 2 cores and one to 10 us about 5 minutes; to keep "
        "`make audit` within 20 minutes there is no float128 run on the 404 x 162 grid at all. Float128 runs on the "
        "coarse grid only, with plain sums, in each (order, frame) pair: to 10 us as the reference of the coarse runs "
        "(the error at 5 and 10 us, before any crack can reach the probe), and, for the mirrored order in the symmetric "
        "frame, to 30 us, past the coarse grid's branching. So the error against float128 is measured on the coarse grid (every "
        "coarse run of float, double and long double has its reference), and the 404 x 162 runs give Table 1, the "
        "divergences, the damage and the cost; the float128 Kahan configurations are not run. Timing: wall times and ns per bond update "
        "compare only when the 2 cores are otherwise idle (see each run's time in the provenance table); on a shared "
        "machine runs of the same arithmetic were seen to vary by up to 10x, and then the fastest run of an arithmetic is "
        "the best estimate of its cost."),
    "discussion": [
        "Which arithmetic the paper used is not known; the Table 1 comparison lets the data say which of ours have the "
        "paper's magnitudes. The early values (5, 10 us) are pure round-off carried by the elastic waves, so they "
        "scale with the scalar's epsilon and with how unmirrored the sums are; the late values (30, 40 us) are set by "
        "whether mirror bonds break at different steps, which amplifies the round-off to the size of the crack's own "
        "asymmetry.",
        "The mirrored order in the symmetric frame computes the k-th term of every node's force sum as the exact mirror "
        "of the k-th term of its mirror node's sum, so every mirror pair stays equal to the bit whatever the type or the "
        "accumulator, through branching; the biased frame with the mirrored order isolates what the coordinates alone "
        "contribute: the bond vectors of mirror bonds are rounded differently because y_mirror is not -y there.",
        "Kahan (Neumaier) summation compensates the round-off of each force sum, but not that of the bond forces "
        "themselves or of the time integration, so it does not take a type's error down to the next type's.",
    ],
    "paper": {"file": "../reference/paper.json", "section": "audit"},
    "runs": runs,
    "tables": [
        {"kind": "versus_paper",
         "title": "Table 1 reproduced: mirror-pair divergence |d_y(a) + d_y(b)| / |d_y(a)| of every 404 x 162 configuration beside the paper's column for its frame, and ours / paper",
         "quantity": "divergence", "times": TABLE1_TIMES, "runs": full_medium,
         "paper": {"symmetric": "data.divergence.symmetric", "biased": "data.divergence.biased"}, "factor": 10},
        {"kind": "versus_paper",
         "title": "The same on the coarse 203 x 82 grid (the paper's Table 1 is for 404 x 162: shown for the trend only)",
         "quantity": "divergence", "times": TABLE1_TIMES, "runs": full_coarse,
         "paper": {"symmetric": "data.divergence.symmetric", "biased": "data.divergence.biased"}, "factor": 10},
        {"kind": "runs",
         "title": "The cost of accuracy (coarse grid, where every configuration has its float128 reference): time per bond update and the displacement error against float128 before any crack reaches the probe; ratios to double, plain, search, symmetric",
         "runs": all_coarse, "baseline": "c-double-search-plain-sym",
         "quantities": ["ns_per_bond_update", "wall_seconds", {"quantity": "reference_error", "time": 5e-6},
                        {"quantity": "reference_error", "time": 1e-5}, {"quantity": "divergence", "time": 1e-5},
                        {"quantity": "whole_field", "time": 1e-5}]},
        {"kind": "runs",
         "title": "The cost of accuracy on the paper's grid (404 x 162): time per bond update, wall time and the mirror divergence at 40 us; ratios to double, plain, search, symmetric",
         "runs": full_medium, "baseline": "m-double-search-plain-sym",
         "quantities": ["ns_per_bond_update", "wall_seconds", {"quantity": "divergence", "time": 4e-5},
                        {"quantity": "whole_field", "time": 4e-5}, "energy_balance_error"]},
        {"kind": "runs",
         "title": "The mirrored order: over every mirror-pair sample of the run (every 0.5 us), the largest divergences, how many samples are mirrored to the bit, and when the damage first differs between mirror nodes (symmetric frame: what the order alone gives; biased frame: what the coordinates alone contribute)",
         "runs": mirrored_sym + mirrored_biased,
         "quantities": ["max_divergence", "max_whole_field", "exact_mirror_samples", "mirror_samples",
                        "mirror_damage_first_difference", "first_branch_time", "lasting_branches", "mirror_symmetry"]},
        {"kind": "runs",
         "title": "Every 404 x 162 run: symmetry of the crack and the energy balance",
         "runs": full_medium,
         "quantities": ["mirror_damage_first_difference", "max_whole_field", "first_branch_time", "lasting_branches",
                        "mirror_symmetry", "mirror_distance", "energy_balance_error"]},
    ],
    "figures": [
        {"name": "cost-error", "kind": "scatter", "runs": referenced and [n for n in all_coarse if n in referenced],
         "x": {"quantity": "reference_error", "time": 1e-5}, "y": {"quantity": "ns_per_bond_update"},
         "log_x": True, "log_y": True,
         "title": "The price of accuracy (203 x 82): time per bond update against the error vs float128 at 10 us"},
        {"name": "cost-divergence", "kind": "scatter", "runs": full_medium,
         "x": {"quantity": "whole_field", "time": 4e-5}, "y": {"quantity": "ns_per_bond_update"},
         "log_x": True, "log_y": True,
         "title": "The price of symmetry (404 x 162): time per bond update against the whole-field mirror divergence at 40 us",
         "caption": "Runs with divergence exactly 0 (the mirrored order in the symmetric frame) cannot be drawn on the log axis and are listed below."},
        {"name": "divergence-search", "kind": "curves", "series": "divergence", "log_y": True,
         "title": "Mirror-pair divergence, search order, plain sums (404 x 162)",
         "runs": [n for n, s, o, a, f, e in medium if o == "search" and a == "plain" and e >= 4.6e-5],
         "paper": [{"label": "paper, symmetric", "times": "data.times", "values": "data.divergence.symmetric"},
                   {"label": "paper, biased", "times": "data.times", "values": "data.divergence.biased"}],
         "caption": "Lines: ours, sampled every 0.5 us (exact zeros are not drawn on the log axis). Points: the paper's Table 1."},
        {"name": "divergence-kahan", "kind": "curves", "series": "divergence", "log_y": True,
         "title": "Mirror-pair divergence, search order, Kahan sums (404 x 162)",
         "runs": [n for n, s, o, a, f, e in medium if o == "search" and a == "kahan" and e >= 4.6e-5],
         "paper": [{"label": "paper, symmetric", "times": "data.times", "values": "data.divergence.symmetric"},
                   {"label": "paper, biased", "times": "data.times", "values": "data.divergence.biased"}]},
        {"name": "whole-field-mirrored-biased", "kind": "curves", "series": "whole_field", "log_y": True,
         "title": "Whole-field mirror divergence, mirrored order in the biased frame: what the coordinates alone contribute (404 x 162)",
         "runs": [n for n, s, o, a, f, e in medium if o == "mirrored" and f == "biased" and e >= 4.6e-5]},
        {"name": "damage-extremes", "kind": "maps", "columns": 2,
         "caption": "Chosen from the data among the 404 x 162 runs: the most symmetric is the first with the smallest whole-field mirror divergence over the whole run (0 exactly: mirrored order, symmetric frame), the least symmetric the one whose damage at 46 us has the lowest mirror-symmetry score (the fraction of damaged nodes whose mirror node is damaged). The whole-field divergence is not used for the second: float runs whose cracks differ widely in symmetry reach similar maxima (see the mirror statistics table); the damage score measures the cracks themselves.",
         "panels": [{"pick": "min", "among": full_medium, "by": "max_whole_field", "time": 4.6e-5, "label": "most symmetric"},
                    {"pick": "min", "among": full_medium, "by": "mirror_symmetry", "by_time": 4.6e-5, "time": 4.6e-5,
                     "label": "least symmetric"}]},
    ],
}
print(json.dumps(study, indent=2))
