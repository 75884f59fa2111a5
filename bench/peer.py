#!/usr/bin/env python3
"""`make bench-peer`: brittle against LAMMPS PERI (pair_style peri/pmb) on the same case.

The case: Fig. 4a's plate, 404x162, 12 MPa, constant s0, 1840 steps of 25 ns (46 us). LAMMPS
runs this repository's deck, bench/lammps/in.plate.lmp, on the plate that bench/lammps/make_plate.py
writes (pre-crack included), in the paper's model (no partial-volume factor, no contact force:
the one brittle computes), with Debian's `lmp` (and `mpirun` for 2 cores). Before any timing
counts, the first LAMMPS run is checked against brittle: the same family entry count (LAMMPS's
"total # of bonds" against `brittle check`), and crack tips at 46 us within 1 mm of brittle's
(bench/lammps/crack_tips.py on the deck's damage dump against the brittle run's crack.tips).
Each repetition runs LAMMPS then brittle, at 1 then 2 cores, so
slow spells on this shared machine hit both; medians of the repetitions are printed and
written to bench/results/peer.csv and peer.json.

Compared: loop time (LAMMPS's "Loop time", brittle's loop_seconds: the time-step loop with
the outputs each asks for) and wall time of the whole process. The deck's outputs are light
(thermo every 230 steps: kinetic energy and damage sums; one damage dump). fig4a.json asks
brittle for more: the energy series every 1 us (eq. 7 summed per node in long double), the
mirror probe and the crack tips every 0.5 us, one snapshot. So brittle runs twice: as the
scene is written ("brittle") and without the energy series ("brittle-lean", closer to the
deck's outputs).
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
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG4A = os.path.join(REPO, "studies", "scenes", "fig4a.json")
NX, NY, STEPS = 404, 162, 1840
CODES = ("lammps", "brittle", "brittle-lean")


DECK = os.path.join(REPO, "bench", "lammps")
TIP_TOLERANCE = 1e-3  # m: the check, LAMMPS's tips within 1 mm of brittle's


def make_plate(workdir):
    # Debian's python3 (scripts/install-deps.sh peer installs python3-numpy for it), not whatever
    # python3 comes first on PATH.
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    subprocess.run([python, os.path.join(DECK, "make_plate.py"), "--nx", str(NX), "--ny", str(NY),
                    "--out", workdir], check=True, stdout=subprocess.DEVNULL)
    return workdir


def run_lammps(plate_dir, cores, workdir):
    """One run of the deck in plate_dir; the log, the timing and the damage dump go to workdir."""
    log, time_file, dump = (os.path.join(workdir, f) for f in ("log.lammps", "time.txt", "damage.txt"))
    launch = ["lmp"] if cores == 1 else ["mpirun", "--allow-run-as-root", "-np", str(cores), "--bind-to", "core", "lmp"]
    subprocess.run(["/usr/bin/time", "-v", "-o", time_file] + launch +
                   ["-in", os.path.join(DECK, "in.plate.lmp"), "-log", log, "-screen", "none",
                    "-var", "steps", str(STEPS), "-var", "dump", dump], cwd=plate_dir, check=True)
    with open(log) as f:
        text = f.read()
    loop = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text, re.M)
    assert loop and (int(loop.group(2)), int(loop.group(3)), int(loop.group(4))) == (cores, STEPS, NX * NY), \
        "LAMMPS did not run the peer's case"
    with open(time_file) as f:
        t = f.read()
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", t).group(1)
    return {"loop_seconds": float(loop.group(1)),
            "wall_seconds": sum(float(x) * 60 ** k for k, x in enumerate(reversed(wall.split(":")))),
            "max_rss_mb": int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024,
            "entries": int(re.search(r"total # of bonds = (\d+)", text).group(1)), "dump": dump}


def brittle_entries(brittle):
    out = subprocess.run([brittle, "check", FIG4A], check=True, capture_output=True, text=True).stdout
    return int(re.search(r"(\d+) family entries", out).group(1))


def check_against_brittle(lammps, brittle_run, expected_entries):
    """The deck is the same problem as brittle's, or its times mean nothing: raise if not."""
    sys.path.insert(0, DECK)
    sys.dont_write_bytecode = True  # no __pycache__ in the source tree
    import crack_tips
    if lammps["entries"] != expected_entries:
        raise SystemExit(f"LAMMPS has {lammps['entries']} family entries, brittle {expected_entries}")
    tips, _ = crack_tips.find_tips(crack_tips.read_damage(lammps["dump"], NX * NY), NX, NY, 0.35, 0.004)
    ours = brittle_run["tips"]
    if len(tips) != len(ours):
        raise SystemExit(f"LAMMPS has {len(tips)} crack tips at 46 us, brittle {len(ours)}")
    # Pair each brittle tip with the nearest LAMMPS tip (one each).
    left, worst = list(tips), 0.0
    for t in ours:
        near = min(left, key=lambda u: math.hypot(u["x"] - t["x"], u["y"] - t["y"]))
        left.remove(near)
        worst = max(worst, math.hypot(near["x"] - t["x"], near["y"] - t["y"]))
    print(f"check: {lammps['entries']} family entries in both; crack tips at 46 us: LAMMPS "
          + ", ".join(f"({u['x'] * 1e3:.2f}, {u['y'] * 1e3:.2f})" for u in tips) + " mm, brittle "
          + ", ".join(f"({u['x'] * 1e3:.2f}, {u['y'] * 1e3:.2f})" for u in ours)
          + f" mm, farthest pair {worst * 1e3:.2f} mm", flush=True)
    if worst > TIP_TOLERANCE:
        raise SystemExit(f"LAMMPS's crack tips are {worst * 1e3:.2f} mm from brittle's (more than 1 mm)")
    return {"entries": expected_entries, "lammps_tips": tips, "brittle_tips": ours, "max_tip_distance_m": worst}


def run_brittle(brittle, cores, workdir, lean=False):
    time_file = os.path.join(workdir, "time.txt")
    out = os.path.join(workdir, "run")
    extra = ["--set", "outputs.energies.every=0"] if lean else []
    subprocess.run(["/usr/bin/time", "-v", "-o", time_file, brittle, "run", FIG4A, "--out", out, "--threads",
                    str(cores), "--force", "--quiet"] + extra, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "fig4a.summary.json")) as f:
        s = json.load(f)
    with open(time_file) as f:
        rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", f.read()).group(1))
    assert (s["nx"], s["ny"], s["steps"]) == (NX, NY, STEPS), "fig4a.json is not the peer's case"
    return {"loop_seconds": s["loop_seconds"], "wall_seconds": s["wall_seconds"], "max_rss_mb": rss_kb / 1024,
            "entries": s["bonds"], "tips": [{"x": x, "y": y} for x, y in s["crack"]["tips"]]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results"))
    ap.add_argument("--reps", type=int, default=int(os.environ.get("REPS", 3)))
    ap.add_argument("--cores", default="1,2")
    args = ap.parse_args()
    brittle = os.path.join(args.build, "bin", "brittle")
    cores_list = [int(c) for c in args.cores.split(",")]
    os.makedirs(args.out, exist_ok=True)
    expected_entries = brittle_entries(brittle)
    plate_dir = make_plate(tempfile.mkdtemp(prefix="brittle-peer-plate-"))
    rows, check = [], None
    with open(os.path.join(args.out, "peer.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["rep", "cores", "code", "loop_seconds", "wall_seconds", "max_rss_mb", "entries", "load_before"])
        for rep in range(args.reps):
            for cores in cores_list:
                for code in CODES:
                    load = os.getloadavg()[0]  # > ~2.2: something else competed for the 2 cores
                    with tempfile.TemporaryDirectory() as tmp:
                        r = (run_lammps(plate_dir, cores, tmp) if code == "lammps"
                             else run_brittle(brittle, cores, tmp, lean=code == "brittle-lean"))
                        if code == "lammps" and check is None:
                            lammps_first = dict(r, dump=os.path.join(plate_dir, "damage.txt"))
                            os.replace(r["dump"], lammps_first["dump"])
                        elif code == "brittle" and check is None:
                            check = check_against_brittle(lammps_first, r, expected_entries)
                    rows.append(dict(r, rep=rep, cores=cores, code=code, load=load))
                    w.writerow([rep, cores, code, r["loop_seconds"], r["wall_seconds"], r["max_rss_mb"], r["entries"],
                                f"{load:.2f}"])
                    f.flush()
                    print(f"rep {rep} cores {cores} {code:8s} loop {r['loop_seconds']:8.2f} s  wall {r['wall_seconds']:8.2f} s",
                          flush=True)
    shutil.rmtree(plate_dir)
    summary = {"case": f"{NX}x{NY}, {STEPS} steps, paper's model", "deck": "bench/lammps/in.plate.lmp",
               "check": check, "reps": args.reps,
               "max_load_before": max(r["load"] for r in rows), "by_cores": {}}
    for cores in cores_list:
        med = {}
        for code in CODES:
            sel = [r for r in rows if r["cores"] == cores and r["code"] == code]
            med[code] = {k: statistics.median(r[k] for r in sel) for k in ("loop_seconds", "wall_seconds", "max_rss_mb")}
            med[code]["entries"] = sel[0]["entries"]
        # Ratios of each repetition's pair (run back to back), then their median.
        for code in ("brittle", "brittle-lean"):
            pairs = [(a, b) for a in rows for b in rows if a["rep"] == b["rep"] and a["cores"] == b["cores"] == cores
                     and a["code"] == "lammps" and b["code"] == code]
            med[code]["loop_ratio"] = statistics.median(a["loop_seconds"] / b["loop_seconds"] for a, b in pairs)
            med[code]["wall_ratio"] = statistics.median(a["wall_seconds"] / b["wall_seconds"] for a, b in pairs)
            print(f"{cores} core(s): LAMMPS loop {med['lammps']['loop_seconds']:.2f} s, {code} loop "
                  f"{med[code]['loop_seconds']:.2f} s: brittle is {med[code]['loop_ratio']:.1f}x faster "
                  f"(wall {med[code]['wall_ratio']:.1f}x), median of {args.reps}")
        summary["by_cores"][str(cores)] = med
    with open(os.path.join(args.out, "peer.json"), "w") as f:
        json.dump(summary, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
