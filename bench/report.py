#!/usr/bin/env python3
"""reports/performance.md from bench/results/ (written by run_bench.py and peer.py).

Tables of ns per bond update for every configuration, the thread speed-up, whole runs,
cost per step against grid size (gnuplot pngcairo plot with its CSV beside it), the LAMMPS
ratio, the targets, the machine: the current numbers only. How the kernel works, where the time
goes and the dated measurement history are in bench/notes.md, which the page names but does not
copy. Standard library only.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The scalars in the engine's order, from its one name table (engine/core/scalar.cpp), spaces as _
# as in bench_step.cpp's benchmark names.
with open(os.path.join(REPO, "engine", "core", "scalar.cpp")) as _table:
    SCALARS = [name.replace(" ", "_") for name in re.findall(r'\{ScalarKind::\w+, "([^"]+)"\}', _table.read())]


def load_micro(path):
    """{(kind, scalar, acc, order, fracture, kernel, threads): counters of the median run, and
    under "best" those of the fastest repetition (when the run recorded it)}."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    out, best = {}, {}
    for b in data["benchmarks"]:
        statistic = b.get("aggregate_name") if b.get("run_type") == "aggregate" else "median"
        if statistic not in ("median", "min"):
            continue
        parts = [p for p in b.get("run_name", b["name"]).split("/") if p != "real_time"]
        threads = int(parts[-1].split(":")[1])
        if parts[0] == "divider_floor":  # divider_floor/<scalar>/threads:1
            key = ("divider_floor", parts[1], threads)
        elif parts[0] == "accuracy":  # accuracy/<scalar>/<accumulator>/<stretch>/<rounding>/threads:1
            key = ("accuracy", parts[1], parts[2], parts[3], parts[4], threads)
        else:
            kind, scalar, acc, order, fracture, kernel = parts[:6]
            key = (kind, scalar, acc, order, fracture, kernel, threads)
        ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        values = {"ms": ms, "ns": b["ns_per_bond_update"], "ns_core": b["ns_per_bond_update_per_core"]}
        (out if statistic == "median" else best)[key] = values
    for key, values in best.items():
        if key in out:
            out[key]["best"] = values
    return out


# paired/<comparison>/<scalar>/<variant...> of bench_step.cpp: what B and A are.
PAIRED = {
    "kahan_over_plain": ("Kahan / plain", "plain", "Kahan"),
    "mirrored_over_search": ("mirrored / search", "search order", "mirrored order"),
    "elastic_over_fracture": ("elastic / fracture", "fracture (constant s0)", "elastic (fracture none)"),
    "two_threads_over_one": ("2 threads / 1 thread (time)", "1 thread", "2 threads"),
    "stable_over_difference": ("stable / difference stretch", "difference", "stable"),
    "double_double_over_double": ("double-double / double", "double", "double-double"),
    "stochastic_over_nearest": ("stochastic / nearest rounding, double", "round to nearest", "stochastic rounding"),
}


def load_paired(path):
    """{(comparison, scalar, variant): counters} from paired.json (bench_step.cpp's `paired`): of
    the one run, or with repetitions the medians over them."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        parts = [p for p in b.get("run_name", b["name"]).split("/") if p != "real_time"]
        if parts[0] != "paired" or (b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median"):
            continue  # with repetitions (fresh engines each), the median over them
        out[(parts[1], parts[2], "/".join(parts[3:]))] = {k: b[k] for k in ("ratio", "ratio_q25", "ratio_q75", "a_ns", "b_ns", "pairs")}
    return out


def paired_values(paired, comparison):
    return [v["ratio"] for (c, _, _), v in sorted(paired.items()) if c == comparison]


def step_speedup_text(paired):
    """The speed-up of one step (double, plain, search) from paired 1- and 2-thread batches."""
    v = paired.get(("two_threads_over_one", "double", "plain/search/constant"))
    return f"; one step, paired batches: {fmt(1 / v['ratio'], 2)}" if v else ""


def paired_lines(paired):
    if not paired:
        return ["Not measured (`make bench` writes bench/results/paired.json)."]
    lines = ["| comparison | scalar | configuration | B / A, median over pairs | middle half of the pairs | A, ns per bond update | B | pairs |",
             "|---|---|---|---:|---|---:|---:|---:|"]
    for (comparison, scalar, variant), v in sorted(paired.items(), key=lambda kv: (list(PAIRED).index(kv[0][0]), kv[0][1], kv[0][2])):
        name, a, b = PAIRED.get(comparison, (comparison, "A", "B"))
        lines.append(f"| {name} (A {a}, B {b}) | {scalar} | {variant.replace('/', ', ')} | {fmt(v['ratio'])} | "
                     f"{fmt(v['ratio_q25'])}..{fmt(v['ratio_q75'])} | {fmt(v['a_ns'])} | {fmt(v['b_ns'])} | {int(v['pairs'])} |")
    return lines


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def med(values):
    values = list(values)
    return statistics.median(values) if values else float("nan")


def alone(runs):
    """Runs that had the machine to themselves (not one of a side-by-side pair)."""
    return [r for r in runs if r.get("side_by_side", "0") in ("", "0")]


def paired_speedups(runs):
    """(speed-up, ceiling) medians over repetitions. Speed-up: the 1-thread loop over the
    2-thread loop of the same repetition (back to back, so a slow spell of the host hits both).
    Ceiling: 2 x the 1-thread loop over the slower of the two 1-thread runs that ran side by
    side in that repetition, the speed-up two independent copies got from the machine then."""
    by_rep = {}
    for r in runs:
        by_rep.setdefault(r["rep"], []).append(r)
    speedups, ceilings = [], []
    for rows in by_rep.values():
        one = [float(r["loop_seconds"]) for r in alone(rows) if int(r["threads"]) == 1]
        two = [float(r["loop_seconds"]) for r in alone(rows) if int(r["threads"]) == 2]
        pair = [float(r["loop_seconds"]) for r in rows if r.get("side_by_side") == "1"]
        if one and two:
            speedups.append(one[0] / two[0])
        if one and len(pair) == 2:
            ceilings.append(2 * one[0] / max(pair))
    return med(speedups), med(ceilings)


def micro_ceiling(micro):
    """2 x one step on 1 thread over two 1-thread steps side by side (bench_step.cpp)."""
    one = micro.get(("step", "double", "plain", "search", "constant", "fast", 1))
    pair = micro.get(("side_by_side", "double", "plain", "search", "constant", "fast", 2))
    return 2 * one["ms"] / pair["ms"] if one and pair else float("nan")


def fmt(x, digits=3):
    return "–" if x != x else f"{x:.{digits}f}"


def micro_tables(micro):
    lines = []
    lines.append("| scalar | accumulator | order | fracture | 1 thread | 2 threads | 2 threads, per core | speed-up |")
    lines.append("|---|---|---|---|---:|---:|---:|---:|")
    for scalar in SCALARS:
        for acc in ("plain", "kahan"):
            for order in ("search", "mirrored"):
                for fracture in ("constant", "none"):
                    one = micro.get(("step", scalar, acc, order, fracture, "fast", 1))
                    two = micro.get(("step", scalar, acc, order, fracture, "fast", 2))
                    if not one and not two:
                        continue
                    n1 = one["ns"] if one else float("nan")
                    n2 = two["ns"] if two else float("nan")
                    n2c = two["ns_core"] if two else float("nan")
                    lines.append(f"| {scalar.replace('_', ' ')} | {acc} | {order} | {fracture} | {fmt(n1)} | {fmt(n2)} | "
                                 f"{fmt(n2c)} | {fmt(n1 / n2, 2)} |")
    for threads in (1, 2):
        ref = micro.get(("step", "double", "plain", "search", "constant", "reference", threads))
        fast = micro.get(("step", "double", "plain", "search", "constant", "fast", threads))
        if ref:
            lines.append(f"| double (reference kernel, {threads} thread{'s' if threads > 1 else ''}) | plain | search | "
                         f"constant | {fmt(ref['ns']) if threads == 1 else ''} | {fmt(ref['ns']) if threads == 2 else ''} | "
                         f"{fmt(ref['ns_core']) if threads == 2 else ''} | fast is {fmt(ref['ns'] / fast['ns'], 1) if fast else '–'}x faster |")
    return lines


def divider_floor_lines(micro):
    """The divide/square-root unit's floor (bench_step.cpp's divider_floor) against the loop."""
    parts = []
    for scalar in ("double", "float"):
        floor = micro.get(("divider_floor", scalar, 1))
        loop = micro.get(("step", scalar, "plain", "search", "constant", "fast", 1))
        if floor and loop:
            parts.append(f"{scalar} {fmt(floor['ns'])} (the plain search loop takes {fmt(loop['ns'] / floor['ns'], 2)}x that)")
    if not parts:
        return []
    return ["", "The divide/square-root unit's floor, measured in the same run (`divider_floor/...`: a bond's square "
            "root and two divisions for a pack, eight bonds at a time, nothing else), in ns per bond update: "
            + "; ".join(parts) + ". No loop with the reference's arithmetic can go below it on one core."]


def diagnostics_lines(micro, runs):
    lines = []
    for threads in (1, 2):
        d = micro.get(("diagnostics", "double", "plain", "search", "constant", "fast", threads))
        s = micro.get(("step", "double", "plain", "search", "constant", "fast", threads))
        if not d or not s:
            continue
        loop = med(float(r["loop_seconds"]) for r in alone(runs) if int(r["threads"]) == threads)
        steps = med(int(r["steps"]) for r in alone(runs) if int(r["threads"]) == threads) if runs else 1840
        run_ms = loop * 1e3 if loop == loop else s["ms"] * steps
        # Fig. 4a: energies every 1 us (47 samples with t = 0), damage for the crack every 0.5 us
        # (92 samples), one snapshot at 46 us (damage and displacement fields).
        energy_ms = d["ms"]  # energy density + damage; damage alone is a per-node pass, ~1% of it
        lines.append(f"| {threads} | {fmt(s['ms'])} | {fmt(energy_ms)} | {fmt(energy_ms / s['ms'], 2)} | "
                     f"{fmt(100 * energy_ms / run_ms, 2)} % | {fmt(100 * 47 * energy_ms / run_ms, 1)} % |")
    if lines:
        lines = ["| threads | one step, ms | energy density + damage, ms | in steps | one snapshot's diagnostics, share of the Fig. 4a run | the 1-us energy series (47 samples), share |",
                 "|---:|---:|---:|---:|---:|---:|"] + lines
    return lines


def runs_lines(runs):
    if not runs:
        return []
    lines = ["| threads | loop s (median, min..max) | wall s | ns per bond update | ns per bond update per core | peak RSS MB | speed-up |",
             "|---:|---:|---:|---:|---:|---:|---:|"]
    base = None
    for threads in (1, 2):
        sel = [r for r in alone(runs) if int(r["threads"]) == threads]
        if not sel:
            continue
        loops = [float(r["loop_seconds"]) for r in sel]
        loop = med(loops)
        base = base or loop
        ns = med(float(r["ns_per_bond_update"]) for r in sel)
        lines.append(f"| {threads} | {fmt(loop, 2)} ({fmt(min(loops), 2)}..{fmt(max(loops), 2)}) | "
                     f"{fmt(med(float(r['wall_seconds']) for r in sel), 2)} | {fmt(ns)} | {fmt(ns * threads)} | "
                     f"{fmt(med(int(r['max_rss_kb']) for r in sel) / 1024, 0)} | {fmt(base / loop, 2)} |")
    pair = [float(r["loop_seconds"]) for r in runs if r.get("side_by_side") == "1"]
    speedup, ceiling = paired_speedups(runs)
    lines.append("")
    lines.append(f"Speed-up per repetition (1-thread loop / 2-thread loop, back to back), median: {fmt(speedup, 2)}. "
                 + (f"Two 1-thread runs side by side (one per core) took {fmt(med(pair), 2)} s "
                    f"({fmt(min(pair), 2)}..{fmt(max(pair), 2)}): the machine's own ceiling for the speed-up at the "
                    f"time, 2 x t(1 thread) / t(side by side), median {fmt(ceiling, 2)}; the engine reached "
                    f"{fmt(100 * speedup / ceiling, 0)} % of it." if pair else ""))
    hashes = {r["state_sha256"] for r in runs}
    lines.append("")
    lines.append(f"Final state hash of every run: {'`' + hashes.pop()[:16] + '…` (identical for 1 and 2 threads)' if len(hashes) == 1 else 'DIFFERENT: ' + ', '.join(sorted(hashes))}.")
    return lines


def gnuplot_png(png, height, body):
    """A log-log PNG of a CSV (900 wide, gnuplot): the set-up every figure of this page shares,
    then `body` (labels, key, plot)."""
    script = f"""
set terminal pngcairo size 900,{height} font ",11"
set output '{png}'
set datafile separator ','
set logscale xy
set grid
{body}
"""
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def scaling(scal, out_dir):
    if not scal:
        return [], None
    rows = []
    for nx, ny in sorted({(int(r["nx"]), int(r["ny"])) for r in scal}):
        sel = [r for r in scal if int(r["nx"]) == nx and int(r["ny"]) == ny]
        row = {"nx": nx, "ny": ny, "nodes": nx * ny, "bonds": int(sel[0]["bonds"])}
        for t in (1, 2):
            st = [r for r in sel if int(r["threads"]) == t]
            row[f"ms{t}"] = med(float(r["ms_per_step"]) for r in st)
            row[f"ns{t}"] = med(float(r["ns_per_bond_update"]) for r in st)
            row[f"rss{t}"] = med(int(r["max_rss_kb"]) for r in st) / 1024
        rows.append(row)
    csv_path = os.path.join(out_dir, "performance_scaling.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["nx", "ny", "nodes", "bond_entries", "ms_per_step_1_thread", "ms_per_step_2_threads",
                    "ns_per_bond_update_1_thread", "ns_per_bond_update_2_threads", "peak_rss_mb"])
        for r in rows:
            w.writerow([r["nx"], r["ny"], r["nodes"], r["bonds"], f"{r['ms1']:.4f}", f"{r['ms2']:.4f}",
                        f"{r['ns1']:.4f}", f"{r['ns2']:.4f}", f"{max(r['rss1'], r['rss2']):.1f}"])
    lines = ["| grid | nodes | bond entries | ms per step, 1 thread | ms per step, 2 threads | ns per bond update, 1 / 2 threads | speed-up | peak RSS MB | RSS per node, bytes |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        rss = max(r["rss1"], r["rss2"])
        lines.append(f"| {r['nx']}x{r['ny']} | {r['nodes']:,} | {r['bonds']:,} | {fmt(r['ms1'])} | {fmt(r['ms2'])} | "
                     f"{fmt(r['ns1'])} / {fmt(r['ns2'])} | {fmt(r['ms1'] / r['ms2'], 2)} | {fmt(rss, 0)} | {fmt(rss * 2**20 / r['nodes'], 0)} |")
    if len(rows) >= 2:
        a, b = rows[-2], rows[-1]
        slope = (max(b["rss1"], b["rss2"]) - max(a["rss1"], a["rss2"])) * 2**20 / (b["nodes"] - a["nodes"])
        lines.append("")
        lines.append(f"Marginal memory between the two largest grids: {slope:.0f} bytes per node (the rest is the "
                     "program, its libraries and fixed buffers).")
    png = None
    if shutil.which("gnuplot"):
        png = os.path.join(out_dir, "performance_scaling.png")
        gnuplot_png(png, 560, f"""set key top left
set xlabel 'nodes'
set ylabel 'ms per step'
set title 'brittle fast kernel: cost per Velocity-Verlet step (fig4a scene, 400 steps)'
plot '{csv_path}' every ::1 using 3:5 with linespoints lw 2 pt 7 title '1 thread', \\
     '' every ::1 using 3:6 with linespoints lw 2 pt 5 title '2 threads', \\
     '' every ::1 using 3:($3*{rows[0]['ms1'] / rows[0]['nodes']}) with lines dt 2 title 'proportional to nodes (from the smallest grid, 1 thread)'
""")
    return lines, png


def peer_lines(peer):
    if not peer:
        return ["Not measured yet: run `make bench-peer`."]
    check = peer.get("check")
    checked = (f" (checked: {check['entries']:,} family entries in both, crack tips at 46 us within "
               f"{check['max_tip_distance_m'] * 1e3:.2f} mm of brittle's)" if check else "")
    lines = [f"Case: {peer['case']}; deck `{peer.get('deck', peer.get('peer_dir'))}`{checked}; medians of {peer['reps']} back-to-back repetitions "
             "(LAMMPS, brittle, brittle-lean at 1 core, then at 2). brittle = `fig4a.json` as written (energy "
             "series every 1 us, mirror probe and crack every 0.5 us, one snapshot); brittle-lean = the same without "
             "the energy series (the deck prints kinetic energy and damage every 230 steps).", "",
             "| cores | code | loop s | wall s | LAMMPS / this, loop | LAMMPS / this, wall | ns per entry per step (loop) | peak RSS MB |",
             "|---:|---|---:|---:|---:|---:|---:|---:|"]
    for cores, m in sorted(peer["by_cores"].items()):
        for code in ("lammps", "brittle", "brittle-lean"):
            if code not in m:
                continue
            r = m[code]
            ns = r["loop_seconds"] * 1e9 / (1840 * r["entries"])
            ratio = f"**{fmt(r['loop_ratio'], 1)}x**" if "loop_ratio" in r else ""
            wall = f"{fmt(r['wall_ratio'], 1)}x" if "wall_ratio" in r else ""
            lines.append(f"| {cores} | {code} | {fmt(r['loop_seconds'], 2)} | {fmt(r['wall_seconds'], 2)} | {ratio} | {wall} | "
                         f"{fmt(ns, 3)} | {fmt(r['max_rss_mb'], 0)} |")
    return lines


def targets_lines(micro, runs, peer, paired):
    def g(*key):
        return micro.get(key, {}).get("ns", float("nan"))

    def gc(*key):
        return micro.get(key, {}).get("ns_core", float("nan"))

    def best(counter, *key):
        return micro.get(key, {}).get("best", {}).get(counter, float("nan"))

    d1, d2c = g("step", "double", "plain", "search", "constant", "fast", 1), gc("step", "double", "plain", "search", "constant", "fast", 2)
    f1, f2c = g("step", "float", "plain", "search", "constant", "fast", 1), gc("step", "float", "plain", "search", "constant", "fast", 2)
    bd1, bd2c = best("ns", "step", "double", "plain", "search", "constant", "fast", 1), best("ns_core", "step", "double", "plain", "search", "constant", "fast", 2)
    bf1, bf2c = best("ns", "step", "float", "plain", "search", "constant", "fast", 1), best("ns_core", "step", "float", "plain", "search", "constant", "fast", 2)

    kahan = [g("step", s, "kahan", o, "constant", "fast", 1) / g("step", s, "plain", o, "constant", "fast", 1)
             for s in ("float", "double") for o in ("search", "mirrored")]
    mirrored = [g("step", s, a, "mirrored", "constant", "fast", 1) / g("step", s, a, "search", "constant", "fast", 1)
                for s in ("float", "double") for a in ("plain", "kahan")]
    kahan_best = [best("ns", "step", s, "kahan", o, "constant", "fast", 1) / best("ns", "step", s, "plain", o, "constant", "fast", 1)
                  for s in ("float", "double") for o in ("search", "mirrored")]
    mirrored_best = [best("ns", "step", s, a, "mirrored", "constant", "fast", 1) / best("ns", "step", s, a, "search", "constant", "fast", 1)
                     for s in ("float", "double") for a in ("plain", "kahan")]
    kahan_paired, mirrored_paired = paired_values(paired, "kahan_over_plain"), paired_values(paired, "mirrored_over_search")

    def ratio_text(values, digits):
        """The paired ratios decide (next section); the separate medians of the table follow."""
        if not values:
            return "medians of separate repetitions "
        return (f"{fmt(min(values), digits)}..{fmt(max(values), digits)} (paired batches, the verdict's basis); "
                f"medians of separate repetitions ")
    speedup, ceiling = paired_speedups(runs)
    loops = {t: med(float(r["loop_seconds"]) for r in alone(runs) if int(r["threads"]) == t) for t in (1, 2)}
    medians_ratio = loops[1] / loops[2] if runs else float("nan")
    step_ceiling = micro_ceiling(micro)
    floor = {scalar: micro.get(("divider_floor", scalar, 1), {}).get("ns", float("nan")) for scalar in ("float", "double")}

    def floor_row(median1, median2c, best1, floor_ns, limit):
        """The target: the 1-thread median within `limit` times the divide/square-root floor
        measured in the same run; the per-core figures of both thread counts follow."""
        ratio = median1 / floor_ns
        text = (f"{fmt(ratio, 2)}x the floor: {fmt(median1)} ns per bond update (1 thread; fastest repetition "
                f"{fmt(best1)}), floor {fmt(floor_ns)}; 2 threads {fmt(median2c)} per core")
        return text, ratio <= limit
    double_text, double_met = floor_row(d1, d2c, bd1, floor["double"], 1.3)
    float_text, float_met = floor_row(f1, f2c, bf1, floor["float"], 1.5)
    rows = [("double, plain, search: ns per bond update / the divider's floor", "≤ 1.3",
             double_text + f"; two 1-thread steps side by side: speed-up ceiling {fmt(step_ceiling, 2)}", double_met),
            ("float, plain, search: ns per bond update / the divider's floor", "≤ 1.5", float_text, float_met),
            ("Kahan / plain (float, double; both orders; 1 thread)", "≤ 1.3",
             ratio_text(kahan_paired, 2) +
             f"{fmt(min(kahan), 2)}..{fmt(max(kahan), 2)}; fastest repetitions {fmt(min(kahan_best), 2)}..{fmt(max(kahan_best), 2)}",
             max(kahan_paired or kahan) <= 1.3),
            ("mirrored / search (float, double; both accumulators)", "≤ 1.02",
             ratio_text(mirrored_paired, 3) +
             f"{fmt(min(mirrored), 3)}..{fmt(max(mirrored), 3)}; fastest repetitions {fmt(min(mirrored_best), 3)}..{fmt(max(mirrored_best), 3)}",
             max(mirrored_paired or mirrored) <= 1.02),
            ("2 threads vs 1, whole Fig. 4a run", "≥ 1.8",
             f"{fmt(speedup, 2)} (median of back-to-back pairs; ratio of the medians {fmt(medians_ratio, 2)}; the "
             f"machine's ceiling then, two 1-thread runs side by side: {fmt(ceiling, 2)})" + step_speedup_text(paired),
             speedup >= 1.8)]
    # The two costly scalars: the paired ratio and the ratio of the separate 1-thread medians, both
    # from this run; the target is met only if both are within it (a batch of double right after
    # one of these runs slower than double's own step, bench/notes.md, so the two can differ).
    double_step = micro.get(("step", "double", "plain", "search", "constant", "fast", 1))
    costly = [("double_double_over_double", "double-double / double", 15,
               micro.get(("step", "double-double", "plain", "search", "constant", "fast", 1))),
              ("stochastic_over_nearest", "stochastic / nearest rounding in double", 10,
               micro.get(("accuracy", "double", "plain", "difference", "stochastic", 1)))]
    for comparison, name, limit, step in costly:
        pairs = paired_values(paired, comparison)
        if not pairs:
            continue
        separate = step["ns"] / double_step["ns"] if step and double_step else float("nan")
        rows.append((f"{name}, fast kernel (plain, search, constant; 1 thread)", f"≤ {limit}",
                     f"{fmt(pairs[0], 2)} (paired batches); {fmt(separate, 2)} (medians of separate steps)",
                     pairs[0] <= limit and separate <= limit))
    if peer:
        for cores, m in sorted(peer["by_cores"].items()):
            full, lean = m["brittle"]["loop_ratio"], m["brittle-lean"]["loop_ratio"]
            rows.append((f"faster than LAMMPS PERI, {cores} core(s), loop time (fig4a as written / lean)", "≥ 20",
                         f"{fmt(full, 1)}x / {fmt(lean, 1)}x", min(full, lean) >= 20))
    lines = ["| target | wanted | measured | met |", "|---|---|---|---|"]
    for name, want, got, ok in rows:
        lines.append(f"| {name} | {want} | {got} | {'yes' if ok else '**no**'} |")
    lines.append("")
    return lines


def mpi_lines(mpi):
    """1 x 2 against 2 x 1 (mpi.csv) and a model of the step time from 1 to 10^5 ranks."""
    if not mpi:
        return ["Not measured (`make bench-mpi`, or `make bench`, writes bench/results/mpi.csv; needs mpirun)."]
    grids = sorted({(int(r["nx"]), int(r["ny"])) for r in mpi})
    lines = ["| grid | 1 x 2 loop (s) | 2 x 1 loop (s) | 2 x 1 / 1 x 2 (paired median) | target <= 1.10 | halo share | samples share | gather share | bits |",
             "|---|---|---|---|---|---|---|---|---|"]
    fit = {}
    for nx, ny in grids:
        rows = [r for r in mpi if (int(r["nx"]), int(r["ny"])) == (nx, ny)]
        by_rep = {}
        for r in rows:
            by_rep.setdefault(r["rep"], {})[(int(r["ranks"]), int(r["threads"]))] = r
        pairs = [v for v in by_rep.values() if (1, 2) in v and (2, 1) in v]
        t12 = med([float(v[(1, 2)]["loop_seconds"]) for v in pairs])
        t21 = med([float(v[(2, 1)]["loop_seconds"]) for v in pairs])
        ratio = med([float(v[(2, 1)]["loop_seconds"]) / float(v[(1, 2)]["loop_seconds"]) for v in pairs])
        halo = med([float(v[(2, 1)]["halo_seconds"]) / float(v[(2, 1)]["loop_seconds"]) for v in pairs])
        gather = med([float(v[(2, 1)]["gather_seconds"]) / float(v[(2, 1)]["loop_seconds"]) for v in pairs])
        samples = med([float(v[(2, 1)].get("sample_seconds") or 0) / float(v[(2, 1)]["loop_seconds"]) for v in pairs])
        same = len({r["state_sha256"] for r in rows}) == 1
        lines.append(f"| {nx}x{ny} | {fmt(t12)} | {fmt(t21)} | {fmt(ratio)} | {'yes' if ratio <= 1.10 else 'no'} | "
                     f"{100 * halo:.1f} % | {100 * samples:.1f} % | {100 * gather:.1f} % | {'same' if same else 'DIFFER'} |")
        steps = int(rows[0]["steps"])
        fit[(nx, ny)] = {"steps": steps, "t12": t12, "t21": t21,
                         "halo": med([float(v[(2, 1)]["halo_seconds"]) for v in pairs]) / steps,
                         "samples": med([float(v[(2, 1)].get("sample_seconds") or 0) for v in pairs]) / steps,
                         "gather": med([float(v[(2, 1)]["gather_seconds"]) for v in pairs])}  # one gather: the end
    radius, crossing = 4, 1.67  # m = 4.01: stencil radius (rows) and rows' worth of bonds crossing a rank edge
    lines += ["", "Halo per step and rank (double, 2 ranks): u_x and u_y, 4 rows x nx nodes x 8 bytes each way: "
              + ", ".join(f"{nx}x{ny} {2 * radius * nx * 8:,} bytes in 2 messages sent and as many received"
                          for nx, ny in grids)
              + " (3 messages with the damage-dependent s_crit; a rank between two others twice that). Halo "
              "seconds are rank 0's wall time in the exchange, waits for the other rank included. Samples: what the "
              "checks (every 20 steps) and samples exchange instead of the plate, each rank the mirror images of "
              "its own rows below the crack line for a mirror sample (u_x, u_y and the damage, 24 bytes a node in double) and a few bytes per "
              "row to rank 0; the gather brings rank 0 the plate only for a snapshot, a checkpoint and the outputs "
              "at the end (here once).",
              "", "What the same bits cost: every rank but the lowest also evaluates the bonds crossing its lower edge "
              f"(their other end's rank evaluates them too), {crossing} rows' worth, i.e. (P - 1) x {crossing} / ny of "
              "all bond evaluations: " + ", ".join(f"{nx}x{ny} at 2 ranks {100 * crossing / ny:.2f} %" for nx, ny in grids)
              + " (counted from the stencil, not timed). A reduction across ranks (each crossing bond evaluated once, "
              "its term sent back to the other rank) would save that and add a second message per neighbour and "
              "step (the terms one by one, so that each node still adds them in its family order)."]
    # The model, from the smaller grid's pair: compute per node-step c (1 x 2: two cores), the halo per
    # step h (constant per rank for row strips), the samples' exchanges per own node and step s (each
    # rank the images of its own rows below the crack line: shrinks as 1/P), and one gather per snapshot, g per node
    # (rank 0 receives the other ranks' rows), which is not a per-step term.
    small, large = grids[0], grids[-1]
    f0 = fit[small]
    nodes0 = small[0] * small[1]
    c = 2 * f0["t12"] / (f0["steps"] * nodes0)
    # halo seconds per byte sent, from the pair: at P = 2 each rank sends one neighbour radius rows of u
    h_per_byte = f0["halo"] / (radius * small[0] * 16)
    g_per_node = f0["gather"] / (nodes0 / 2)
    s_per_node = f0["samples"] / (nodes0 / 2)

    def model(nx, ny, p, three_d=False):
        nodes = nx * ny
        neighbours = 1 if p == 2 else 2
        if three_d:  # a cube of nodes split into P cubes: halo ~ surface (N/P)^(2/3), up to six faces of u (3 components)
            side = (nodes / p) ** (1 / 3)
            compute = c * 5 * nodes / p  # a 3D family at m = 4 holds ~5x the 2D one's bonds
            halo = 0 if p == 1 else h_per_byte * min(6, 3 * neighbours) * radius * side * side * 24
        else:
            if p > ny:
                return None
            compute = c * (nodes / p + (crossing * nx if p > 1 else 0))
            halo = 0 if p == 1 else h_per_byte * neighbours * radius * nx * 16
        samples = 0 if p == 1 else s_per_node * nodes / p
        return compute + halo + samples
    if large != small:
        f1 = fit[large]
        pred = model(large[0], large[1], 2) * f1["steps"]
        lines += ["", f"**Model** (from the {small[0]}x{small[1]} pair): step = c N / P + c 1.67 nx (the crossing bonds an "
                  f"upper rank evaluates too) + h (halo: radius rows of u to each neighbour, the same per rank for row strips, at the measured seconds per byte) + s N / P (the "
                  f"samples' exchanges), with c = {c * 1e9:.1f} ns per node-step, h = {f0['halo'] * 1e6:.1f} us per step at "
                  f"nx = {small[0]} ({h_per_byte * 1e12:.0f} ps per byte, waits included), s = {s_per_node * 1e9:.3f} ns per node-step; "
                  f"and g N (1 - 1/P) per snapshot, checkpoint and end, g = {g_per_node * 1e9:.1f} ns per node (one gather of the "
                  f"outputs' arrays, measured once per run). "
                  f"Check against the other measured point, {large[0]}x{large[1]} on 2 x 1: predicted "
                  f"{fmt(pred)} s, measured {fmt(f1['t21'])} s ({100 * (pred / f1['t21'] - 1):+.0f} %)."]
    lines += ["", "| ranks P | 2D 1603x642 step (ms) | speed-up | 2D 16003x6402 step (ms) | speed-up | 3D-sized 400^3 step (ms) | speed-up |",
              "|---|---|---|---|---|---|---|"]
    base = {k: model(*k[:2], 1, k[2]) for k in ((1603, 642, False), (16003, 6402, False), (64000, 1000, True))}
    for p in (1, 2, 10, 100, 1000, 10**4, 10**5):
        cells = []
        for k in ((1603, 642, False), (16003, 6402, False), (64000, 1000, True)):
            t = model(k[0], k[1], p, k[2])
            cells += ["n/a (more ranks than rows)", ""] if t is None else [f"{t * 1e3:.3g}", f"{base[k] / t:.3g}"]
        lines.append(f"| {p:,} | " + " | ".join(cells) + " |")
    lines += ["", "Where it stops: every per-step term but the halo shrinks with P (the checks and samples are "
              "computed by rows on their ranks; rank 0 receives the plate only for snapshots, checkpoints and the "
              "end), so the step time levels off at the halo h once c N / P falls below it; row strips also end "
              "at one rank per row (P = ny). What does not shrink is memory: every rank still holds the plate "
              "(\"Memory per rank\" below). The 3D-sized column assumes cubic blocks (not built: the ranks split "
              "rows only) and a 3D family of about 5x the 2D one's bonds; it is a model, not a measurement."]
    return lines


# The cost-of-accuracy figure: each configuration's 1-thread step time from this run of the
# micro-benchmarks beside its error against the double-double reference, which the precision
# audit measured (reports/audit/cost-error.csv: 203 x 82, search order, symmetric frame, 5 us, before any crack; an
# error is a property of the bits, so it does not depend on the machine or the moment). Rows:
# (label, scalar as in the benchmarks' names, accumulator, stretch, rounding, the audit's run).
ACCURACY_CONFIGS = [
    ("float", "float", "plain", "difference", "nearest", "c-float-search-plain-sym"),
    ("float, Kahan", "float", "kahan", "difference", "nearest", "c-float-search-kahan-sym"),
    ("float, stable stretch", "float", "plain", "stable", "nearest", "c-float-search-plain-sym-stable"),
    ("float, stochastic rounding", "float", "plain", "difference", "stochastic", "c-float-search-plain-sym-stochastic"),
    ("double", "double", "plain", "difference", "nearest", "c-double-search-plain-sym"),
    ("double, Kahan", "double", "kahan", "difference", "nearest", "c-double-search-kahan-sym"),
    ("double, stable stretch", "double", "plain", "stable", "nearest", "c-double-search-plain-sym-stable"),
    ("double, stochastic rounding", "double", "plain", "difference", "stochastic", "c-double-search-plain-sym-stochastic"),
    ("long double", "long_double", "plain", "difference", "nearest", "c-ldouble-search-plain-sym"),
    ("long double, Kahan", "long_double", "kahan", "difference", "nearest", "c-ldouble-search-kahan-sym"),
    ("long double, stable stretch", "long_double", "plain", "stable", "nearest", "c-ldouble-search-plain-sym-stable"),
    ("double-double (against float128)", "double-double", "plain", "difference", "nearest", "c-dd-search-plain-sym"),
]
AUDIT_ERRORS = os.path.join(REPO, "reports", "audit", "cost-error.csv")


def accuracy_rows(micro):
    errors = {r["run"]: float(r["x"]) for r in read_csv(AUDIT_ERRORS)}
    rows = []
    for label, scalar, acc, stretch, rounding, run in ACCURACY_CONFIGS:
        if stretch == "difference" and rounding == "nearest":
            timing = micro.get(("step", scalar, acc, "search", "constant", "fast", 1))
        else:
            timing = micro.get(("accuracy", scalar, acc, stretch, rounding, 1))
        if timing and run in errors:
            rows.append({"label": label, "ns": timing["ns"], "error": errors[run], "run": run})
    return rows


def accuracy_lines(micro, out_dir):
    rows = accuracy_rows(micro)
    if not rows:
        return ["Not measured (`make bench` times the steps; `make audit` writes the errors, reports/audit/cost-error.csv)."], None
    double = next((r["ns"] for r in rows if r["label"] == "double"), float("nan"))
    csv_path = os.path.join(out_dir, "performance_accuracy.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        # label_y: where the figure writes the label, a little above the point, or below it for the
        # Kahan rows, whose points sit next to their plain twins'.
        w.writerow(["configuration", "ns_per_bond_update_1_thread", "over_double", "error_vs_reference_5us", "audit_run", "label_y"])
        for r in rows:
            label_y = r["error"] * (0.15 if "Kahan" in r["label"] else 4)
            w.writerow([r["label"], f"{r['ns']:.4f}", f"{r['ns'] / double:.3f}", f"{r['error']:.4g}", r["run"], f"{label_y:.4g}"])
    lines = ["| configuration | ns per bond update, 1 thread | / double | error vs reference at 5 us | digits (-log10 error) |",
             "|---|---:|---:|---:|---:|"]
    for r in sorted(rows, key=lambda r: r["ns"]):
        digits = -math.log10(r["error"]) if r["error"] > 0 else float("inf")
        lines.append(f"| {r['label']} | {fmt(r['ns'])} | {fmt(r['ns'] / double, 1)} | {r['error']:.3g} | {fmt(digits, 1)} |")
    png = None
    if shutil.which("gnuplot"):
        png = os.path.join(out_dir, "performance_accuracy.png")
        gnuplot_png(png, 600, f"""set key off
set format y '10^{{%L}}'
set xlabel 'ns per bond update (1 thread, 404x162, this run)'
set ylabel 'error vs the reference at 5 us (203x82, make audit)'
set title 'The cost of accuracy: every scalar, stretch form, accumulator and rounding'
plot '{csv_path}' every ::1 using 2:4 with points pt 7 ps 1.5, \\
     '' every ::1 using 2:6:1 with labels offset 1,0 left font ",9"
""")
    return lines, png


def rank_memory_lines(rows):
    """Peak resident memory of every rank at each rank count beside the model (bench/results/rank_memory.csv)."""
    if not rows:
        return ["Not measured (`make bench`, or `python3 bench/run_bench.py --only-memory`, writes bench/results/rank_memory.csv)."]
    by_grid = {}
    for r in rows:
        grid = (int(r["nx"]), int(r["ny"]))
        by_grid.setdefault(grid, {}).setdefault(int(r["ranks"]), {})[int(r["rank"])] = (
            int(r["max_rss_kb"]) / 1024, int(r["model_kb"]) / 1024 if r.get("model_kb") else float("nan"))
    lines = ["The Fig. 4a scene for 20 steps, no snapshot, 1 thread per rank (oversubscribed past 2 ranks); each rank's "
             "peak resident set from its own `/usr/bin/time`, beside what `brittle check --ranks N` predicts "
             "(`engine/scene/rank_memory.hpp`: every rank holds the engine's state; rank 0 also the snapshots and "
             "NAME.h5 built in memory). The last column is what memory would be if each rank held only its share of "
             "the one-rank run's.", "",
             "| grid | ranks | rank 0, MiB | model | other ranks, MiB | model | measured / model, worst | one-rank run / ranks, MiB |",
             "|---|---:|---:|---:|---|---:|---:|---:|"]
    for (nx, ny), by_ranks in sorted(by_grid.items()):
        one = by_ranks.get(1, {}).get(0, (float("nan"), 0))[0]
        for ranks in sorted(by_ranks):
            m = by_ranks[ranks]
            root, root_model = m.get(0, (float("nan"), float("nan")))
            others = [v for k, v in m.items() if k != 0]
            other_text = f"{min(o[0] for o in others):.0f}..{max(o[0] for o in others):.0f}" if others else ""
            other_model = f"{others[0][1]:.0f}" if others else ""
            worst = max(max(a / b, b / a) for a, b in m.values())
            lines.append(f"| {nx}x{ny} | {ranks} | {root:.0f} | {root_model:.0f} | {other_text} | {other_model} | "
                         f"{worst:.2f} | {one / ranks:.0f} |")
    lines += ["", "Every rank allocates plate-sized arrays, so from 2 ranks on no rank's memory falls as ranks are added; "
              "rank 0, which gathers every other rank's rows before each sample, check and checkpoint and builds the "
              "output file in memory, holds about twice what another rank holds. \"measured / model, worst\" is the "
              "larger of measured / model and model / measured over that row's ranks."]
    return lines


def load_note(results, runs, scal, peer):
    """The 1-minute load averages seen during the measurements (above ~2.2: competition)."""
    parts = []
    path = os.path.join(results, "loads.json")
    if os.path.exists(path):
        with open(path) as f:
            loads = json.load(f)
        parts.append("micro-benchmarks started at load " + fmt(loads.get("start", float("nan")), 2))
    for name, rows in (("whole runs", runs), ("scaling runs", scal)):
        values = [float(r["load_before"]) for r in rows if r.get("load_before")]
        if values:
            parts.append(f"{name} {fmt(min(values), 2)}..{fmt(max(values), 2)}")
    if peer and "max_load_before" in peer:
        parts.append(f"peer runs up to {fmt(peer['max_load_before'], 2)}")
    return ("1-minute load average (2 = both cores busy with this benchmark alone): " + "; ".join(parts) + ".") if parts else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--results", default=os.path.join(REPO, "bench", "results"))
    ap.add_argument("--out", default=os.path.join(REPO, "reports", "performance.md"))
    args = ap.parse_args()
    out_dir = os.path.dirname(args.out)
    os.makedirs(out_dir, exist_ok=True)
    micro = load_micro(os.path.join(args.results, "micro.json"))
    paired = load_paired(os.path.join(args.results, "paired.json"))
    runs = read_csv(os.path.join(args.results, "runs.csv"))
    scal = read_csv(os.path.join(args.results, "scaling.csv"))
    peer = None
    if os.path.exists(os.path.join(args.results, "peer.json")):
        with open(os.path.join(args.results, "peer.json")) as f:
            peer = json.load(f)
    machine = {}
    if os.path.exists(os.path.join(args.results, "machine.json")):
        with open(os.path.join(args.results, "machine.json")) as f:
            machine = json.load(f)
    prov = machine.get("provenance", {})

    md = ["# Performance of the fast kernel",
          "",
          "Generated by `bench/report.py` from `bench/results/` (`make bench`, `make bench-peer`); do not edit by hand.",
          "",
          "## Machine",
          "",
          f"- CPU: {machine.get('cpu', '?')}, {machine.get('cores', '?')} cores visible "
          f"(AVX-512: {'yes' if machine.get('avx512f') else 'no'}); caches: "
          f"{', '.join(f'{k} {v}' for k, v in machine.get('caches', {}).items()) or '?'}",
          f"- Measured: {machine.get('date', '?')}; {machine.get('platform', '')}",
          f"- Build: {prov.get('compiler', '?')}, `{prov.get('flags', '?')}`, commit `{str(prov.get('commit', '?'))[:12]}`"
          f"{' (dirty)' if prov.get('dirty') in (True, 'true') else ''}; SIMD packs {prov.get('packs', '?')}",
          "- The 2 cores are shared with other work: every timing is a median of repetitions that alternate "
          "between the configurations compared. " + load_note(args.results, runs, scal, peer),
          "",
          "ns per bond update = wall time of a step / family entries (each bond counted at both ends, like "
          "LAMMPS's partner entries; 3,080,216 for 404x162). Per core = that times the thread count.",
          "",
          "## Targets (404x162, Fig. 4a scene)",
          ""]
    md += targets_lines(micro, runs, peer, paired)
    md += ["", "## One step, every configuration (ns per bond update, 404x162, median of repetitions)", "",
           "Google Benchmark `bench/bench_step.cpp`: `Engine::step()` (kick, drift, bond loop, kick) from the state "
           "of a double run at 10 us; `fracture = none` is the elastic loop (no stretch tests, no bookkeeping).", ""]
    md += micro_tables(micro)
    md += divider_floor_lines(micro)
    md += ["", "## Ratios from paired batches (1 thread unless named, 404x162)", "",
           "A ratio of two medians taken minutes apart carries the host's drifts (on this shared machine a "
           "median moves 10-20 % between spells), so the ratio targets are measured in pairs: `paired/...` in "
           "`bench/bench_step.cpp` alternates 8-step batches of configuration A and B (A B, then B A), each "
           "timed by itself, and takes the median of B / A over the pairs; the table gives the median over three "
           "such runs, each with fresh engines from the 10-us state (where an engine's arrays land in memory "
           "moves its times by a few %; its first batch is not timed).", ""]
    md += paired_lines(paired)
    al, apng = accuracy_lines(micro, out_dir)
    md += ["", "## The cost of accuracy", "",
           "Time per bond update of one step (the table above's scene and state, 1 thread, search order, constant s0; "
           "`step/` and `accuracy/` in `bench/bench_step.cpp`, this run) against the error of the same configuration "
           "against its double-double reference, ||u - u_ref||_2 / ||u_ref||_2 of the displacements at 5 us on 203 x 82 in "
           "the symmetric frame (the precision audit's runs, `reports/audit/cost-error.csv`; errors are properties of "
           "the bits and do not depend on the machine). Stochastic rounding's error is one draw's (seed 1); its "
           "spread over 29 draws is in reports/digits.md. Float128 is the references' own check (the audit has no reference "
           "for it), so it has no point; its step is in the table above.", ""]
    if apng:
        md += [f"![cost of accuracy]({os.path.basename(apng)})", ""]
    md += al
    md += ["", f"Data: [`performance_accuracy.csv`](performance_accuracy.csv)."] if apng else []
    md += ["", "## Diagnostics (energy density and damage)", "",
           "What one snapshot's diagnostics cost (`ForceKernel::energy_density` + `damage`, double), against a step and "
           "against the whole Fig. 4a run of the next section.", ""]
    md += diagnostics_lines(micro, runs)
    md += ["", "## Whole run: Fig. 4a (404x162, 12 MPa, constant s0, 1840 steps)", "",
           "`brittle run studies/scenes/fig4a.json --threads N` (its outputs included: energies every 1 us, crack "
           "every 0.5 us, one snapshot); loop = the time-step loop with those outputs.", ""]
    md += runs_lines(runs)
    sl, png = scaling(scal, out_dir)
    md += ["", "## Cost per step against grid size", "",
           "Fig. 4a's plate at 203x82, 404x162, 803x322 and 1603x642 (same aspect), 400 steps of 12.5 ns (the finest grid's stability bound is 17 ns), no energy series. "
           "Peak RSS from `/usr/bin/time -v` (the larger of the 1- and 2-thread runs).", ""]
    md += sl
    if png:
        md += ["", f"![cost per step against nodes]({os.path.basename(png)})",
               "", f"Data: [`{os.path.basename(png).replace('.png', '.csv')}`]({os.path.basename(png).replace('.png', '.csv')})."]
    mpi = read_csv(os.path.join(args.results, "mpi.csv")) if os.path.exists(os.path.join(args.results, "mpi.csv")) else []
    md += ["", "## MPI: 1 rank x 2 threads against 2 ranks x 1 thread", "",
           "The Fig. 4a scene, 400 steps of 12.5 ns with its samples (energies every 1 us, crack and mirror every "
           "0.5 us), no snapshot; `brittle run --threads 2` against `mpirun -np 2 ... --threads 1`, alternating "
           "(`python3 bench/run_bench.py --only-mpi` runs this row alone).", ""]
    mpi_machine_path = os.path.join(args.results, "mpi_machine.json")
    if mpi and os.path.exists(mpi_machine_path):
        with open(mpi_machine_path) as f:
            mm = json.load(f)
        mp = mm.get("provenance", {})
        md += [f"Measured {mm.get('date', '?')} on {mm.get('cpu', '?')} (AVX-512: {'yes' if mm.get('avx512f') else 'no'}), "
               f"commit `{str(mp.get('commit', '?'))[:12]}`{' (dirty)' if mp.get('dirty') in (True, 'true') else ''}, "
               f"SIMD packs {mp.get('packs', '?')}; 1-minute load before each run "
               f"{min(float(r['load_before']) for r in mpi):.2f}..{max(float(r['load_before']) for r in mpi):.2f}.", ""]
    md += mpi_lines(mpi)
    md += ["", "### Memory per rank", ""]
    md += rank_memory_lines(read_csv(os.path.join(args.results, "rank_memory.csv")))
    md += ["", "## Against LAMMPS PERI (the peer)", ""]
    md += peer_lines(peer)
    md += ["", "## More", "",
           "How the fast kernel works, where the time goes, its design decisions with their measurements, and the "
           "dated history of the measurements behind these tables are in `bench/notes.md`."]
    with open(args.out, "w") as f:
        f.write("\n".join(md) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
