#!/usr/bin/env python3
"""Writes studies/sensitivity.json: the sensitivity study's runs, tables and figures.

The study file is the source of truth (brittle reads only it); this script exists because the
ladder (kind x epsilon) is long to write by hand. Edit the lists below and rerun:
python3 scripts/make-sensitivity-study.py > studies/sensitivity.json
"""
import json
import sys

KINDS = ["velocity", "traction", "coordinates"]
LADDER = [1e-16, 1e-13, 1e-10, 1e-7, 1e-4, 3e-4, 1e-3, 1e-2]
# The machine this study was first run on was shared by many sessions (load 18-25 on 2 cores),
# so the ladder is a factor 1000 apart below 1e-4 and traction and coordinates have fewer rungs;
# coordinates run on the reference kernel, which costs more per step. Add rungs on an idle machine.
LADDER_BY_KIND = {"traction": [1e-10, 1e-4, 1e-3, 1e-2], "coordinates": [1e-10, 1e-4]}
TABLE1_TIMES = [5e-6, 1e-5, 3e-5, 4e-5]
TIMES = [5e-6, 1e-5, 2e-5, 3e-5, 4e-5, 4.6e-5]
SNAPSHOTS = [1e-5, 2e-5, 3e-5, 4e-5, 4.6e-5]
BASE = ["numerics.scalar=double", "numerics.order=mirrored", "numerics.accumulator=plain", "grid.frame=symmetric",
        "grid.nx=404", "grid.ny=162", "time.end=4.6e-05",
        "outputs.snapshots=[" + ",".join(f"{t:g}" for t in SNAPSHOTS) + "]"]
# Round-off sources set beside the ladder as "effective epsilon": the paper's search order in
# double and in float (the biased frame's are in the audit study).
EFFECTIVE = [("s-double-search", ["numerics.order=search"], "double, search order (no perturbation)"),
             ("s-float-search", ["numerics.order=search", "numerics.scalar=float"], "float, search order (no perturbation)"),
]


def tag(eps):
    return f"{eps:.0e}".replace("e-", "em").replace("+", "")


def run_name(kind, eps):
    return f"s-{kind}-{tag(eps)}"


runs = [{"name": "s-baseline", "scene": "scenes/fig4a.json", "set": BASE,
         "label": "exactly symmetric: double, mirrored order, symmetric frame, no perturbation"}]
ladder_runs = {}
for kind in KINDS:
    ladder_runs[kind] = []
    for eps in LADDER_BY_KIND.get(kind, LADDER):
        name = run_name(kind, eps)
        runs.append({"name": name, "scene": "scenes/fig4a.json",
                     "set": BASE + [f"perturbation.kind={kind}", f"perturbation.epsilon={eps:g}"],
                     "label": f"{kind}, epsilon {eps:g}"})
        ladder_runs[kind].append(name)
for name, sets, label in EFFECTIVE:
    runs.append({"name": name, "scene": "scenes/fig4a.json", "set": BASE + sets, "label": label})
all_ladder = [n for k in KINDS for n in ladder_runs[k]]
effective = [n for n, _, _ in EFFECTIVE]


def at(quantity, times):
    return [{"quantity": quantity, "time": t} for t in times]


study = {
    "name": "sensitivity",
    "order": 9,
    "title": "Round-off or instability? Controlled perturbations of an exactly symmetric computation",
    "description": (
        "The paper's Sec. 3.1 says the asymmetry of its cracks comes from round-off that the search order makes "
        "different for mirror nodes, that the sensitivity to such small perturbations is a property of the dynamic "
        "crack's instability, not of branching, and that an exactly symmetric computation is not practical. brittle has "
        "one: the mirrored family order in the symmetric frame keeps every mirror pair equal to the bit (run "
        "s-baseline). Into it we inject a mirror-asymmetric perturbation of known relative size epsilon "
        "(perturbation.kind, perturbation.epsilon; only the upper half is changed, by a fixed hash pattern of the node "
        "index with largest magnitude 1) and watch it grow: the initial velocity of the upper half (scale "
        "sigma / sqrt(rho E), about 1 m/s), the traction on the top row (scale sigma / dx), or the reference coordinates "
        "of the upper half (scale dx; these runs use the reference kernel, which stores every bond vector). Scene: "
        "Fig. 4a's (12 MPa, constant s0, 404 x 162, to 46 us), double. Each rung of the epsilon ladder is one run. "
        "Beside the ladder, two unperturbed runs whose only asymmetry is round-off: the paper's search order in "
        "double and in float; where their "
        "divergence falls on the ladder is the size of perturbation they act like (their effective epsilon). Growth "
        "rates are least-squares fits of ln(whole-field divergence) against time, in three windows taken from each "
        "run's own crack history: before the crack starts, from crack start to the first lasting branch point, and "
        "from there to 46 us. Resolution floor: a relative change below double's epsilon (2.2e-16) of the value it "
        "changes rounds away, so traction at 1e-16 changes only some nodes' forces by one ulp, and coordinates, whose "
        "ulp is that of |x| up to 50 mm (about 7e-18 m, 2.8e-14 dx), keep only part of the pattern below about 1e-13; "
        "the velocity perturbation starts from v = 0 and is represented exactly at every epsilon. What was cut, and "
        "why: the study was first run on a 2-core machine shared by many sessions (load 17 to 25), where a fast-kernel run "
        "took 17 to 90 s and a reference-kernel run 4 to 6 minutes (about 5 times the fast kernel's time per bond update "
        "at the same load), so velocity has the full ladder (a factor 1000 apart, refined near its threshold), traction "
        "four rungs and coordinates two; the biased frame's round-off is in the audit study, not repeated here."),
    "discussion": [],
    "paper": {"file": "../reference/paper.json", "section": "sensitivity"},
    "runs": runs,
    "tables": [
        {"kind": "runs",
         "title": "Every run at 46 us: when the damage first differs between mirror nodes, the crack's history, and how symmetric the crack is",
         "quantities": ["perturbation_epsilon", "max_whole_field", "mirror_damage_first_difference", "crack_start_time",
                        "first_branch_time", "lasting_branches", "mirror_symmetry", "mirror_distance", "tip_spread_y",
                        "max_tip_x"]},
        {"kind": "runs",
         "title": "Growth of the whole-field divergence: fitted rate r of w ~ exp(r t) and R² in each window (windows: 0 to crack start, crack start to first branch time, first branch time to 46 us; both times in the table above)",
         "runs": all_ladder + effective,
         "quantities": ["growth_before_crack", "growth_before_crack_r2", "growth_straight", "growth_straight_r2",
                        "growth_after_branching", "growth_after_branching_r2"]},
        {"kind": "runs",
         "title": "Linear or saturated: the whole-field divergence over epsilon (the same at every epsilon while the response is linear in epsilon)",
         "runs": all_ladder, "quantities": at("whole_field_per_epsilon", TIMES)},
        {"kind": "runs",
         "title": "Effective epsilon: the whole-field divergence of every run; an unperturbed run acts like the rung whose divergence it matches at the same time",
         "quantities": at("whole_field", TIMES)},
        {"kind": "versus_paper",
         "title": "Which epsilon gives Table 1's magnitudes in double: the probe pair's divergence beside the paper's symmetric-frame column, ours / paper, and the runs within a factor 10 at every time",
         "quantity": "divergence", "times": TABLE1_TIMES, "runs": all_ladder + effective,
         "paper": {"symmetric": "data.divergence.symmetric", "biased": "data.divergence.biased"}, "factor": 10},
    ],
    "figures": [],
}
for kind in KINDS:
    study["figures"].append(
        {"name": f"whole-field-{kind}", "kind": "curves", "series": "whole_field", "log_y": True,
         "title": f"Whole-field mirror divergence, {kind} perturbation, per epsilon",
         "runs": ladder_runs[kind] + ["s-double-search", "s-float-search"],
         "caption": "The exactly symmetric baseline is 0 at every sample and cannot be drawn on the log axis; the two "
                    "search-order runs (no perturbation) are drawn for comparison."})
study["figures"].append(
    {"name": "divergence-velocity", "kind": "curves", "series": "divergence", "log_y": True,
     "title": "Probe-pair divergence (Table 1's measure), velocity perturbation, per epsilon",
     "runs": ladder_runs["velocity"] + ["s-double-search", "s-float-search"],
     "paper": [{"label": "paper, symmetric", "times": "data.times", "values": "data.divergence.symmetric"}],
     "caption": "Points: the paper's Table 1, symmetric frame."})
for window, label in [("growth_before_crack", "before the crack starts"), ("growth_straight", "straight crack"),
                      ("growth_after_branching", "after branching")]:
    study["figures"].append(
        {"name": f"{window.replace('_', '-')}", "kind": "scatter", "runs": all_ladder,
         "x": {"quantity": "perturbation_epsilon"}, "y": {"quantity": window}, "log_x": True,
         "title": f"Growth rate of the whole-field divergence against epsilon, {label}"})
study["figures"].append(
    {"name": "damage", "kind": "maps", "columns": 3,
     "title": "Damage at 46 us around the threshold epsilon (velocity), the largest traction and coordinate rungs, and float",
     "panels": [{"run": r, "time": 4.6e-5} for r in ["s-baseline", "s-velocity-1em04", "s-velocity-1em03", "s-velocity-1em02",
                                                     "s-traction-1em02", "s-coordinates-1em04", "s-float-search"]]})
study["discussion"] = [
    "What the ladder shows is a threshold, not an instability. While no bond breaks in one half and not in the other, the "
    "perturbed computation is a linear response to the perturbation: the whole-field divergence over epsilon is the "
    "same on every rung from 1e-10 to 1e-4 (velocity), and from 1e-10 to 1e-4 (traction), at every time until the "
    "damage first differs, and its fitted rate is negative or near zero before the crack starts and while it runs "
    "straight (the R² says how far from an exponential it is): the mirror difference is carried by the elastic waves "
    "and diluted as the displacement grows; it does not feed on the running crack. Below about 1e-12 (velocity) a rung "
    "is under double's own round-off, which the perturbed computation adds once its mirror pairs differ: the 1e-16 and "
    "1e-13 rungs sit on the same floor as the search-order run in double.",
    "The amplification is discrete: a bond breaks on one side and its mirror a step later or not at all, and from that "
    "sample the divergence jumps by orders of magnitude and saturates near the size of the crack's own asymmetry "
    "(0.2 to 0.6 of max |u| whatever epsilon was). The larger the perturbation, the earlier that first different bond: "
    "well after the branching on the smallest rungs that reach it, at the branching on the middle ones, during the "
    "straight run on the largest, which also moves the branching point. The 'growth after branching' rates of those "
    "runs are fits across that jump, not exponents of a smooth growth.",
    "Effective epsilon: an unperturbed run acts like the rung whose divergence it matches at the same time (the "
    "effective-epsilon table; divide a run's whole-field divergence by a ladder's divergence per epsilon in the "
    "linear-or-saturated table). Double with the search order sits on the round-off floor of the double ladder, many "
    "orders of magnitude below the smallest rung whose damage differs, so its crack stays mirrored. Float with the "
    "search order matches the velocity ladder between its 1e-4 and 1e-3 rungs in the elastic phase and breaks the "
    "mirror damage near the branching, as those rungs do; it ends more asymmetric than they do because its round-off "
    "keeps acting at every step, where a rung's perturbation acts once. That is why the paper's Table 1, of "
    "single-precision size, comes with asymmetric cracks, while double with the same search order keeps them mirrored.",
]
json.dump(study, sys.stdout, indent=2, ensure_ascii=False)
sys.stdout.write("\n")
