#!/usr/bin/env python3
"""`make bench-peer`: brittle against LAMMPS PERI (pair_style peri/pmb) on the same case.

The case: Fig. 4a's plate, 404x162, 12 MPa, constant s0, 1840 steps of 25 ns (46 us). LAMMPS
runs the shared deck in MODE=paper (no partial-volume factor, no contact force: the paper's
model, the one brittle computes; its README gives the same bond count, 3,080,216 partner
entries). The deck lives outside this repository: PEER_DIR, default ../shared/peers/lammps
relative to the repository (for a git worktree, also tried beside the main checkout). Each repetition runs LAMMPS then brittle, at 1 then 2 cores, so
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
import os
import re
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG4A = os.path.join(REPO, "studies", "scenes", "fig4a.json")
NX, NY, STEPS = 404, 162, 1840
CODES = ("lammps", "brittle", "brittle-lean")


def find_peer_dir():
    """PEER_DIR, else ../shared/peers/lammps beside the repository; in a git worktree, beside the
    repository the worktree belongs to (its common .git directory's parent) if not beside it."""
    if "PEER_DIR" in os.environ:
        return os.path.abspath(os.environ["PEER_DIR"])
    candidates = [os.path.join(REPO, "..", "shared", "peers", "lammps")]
    try:
        common = subprocess.run(["git", "-C", REPO, "rev-parse", "--path-format=absolute", "--git-common-dir"],
                                capture_output=True, text=True, check=True).stdout.strip()
        candidates.append(os.path.join(os.path.dirname(common), "..", "shared", "peers", "lammps"))
    except (OSError, subprocess.CalledProcessError):
        pass
    for c in candidates:
        if os.path.exists(os.path.join(c, "run.sh")):
            return os.path.abspath(c)
    return os.path.abspath(candidates[0])


def run_lammps(peer_dir, cores, workdir):
    env = dict(os.environ, MODE="paper", NSTEPS=str(STEPS), WORK=workdir)
    out = subprocess.run([os.path.join(peer_dir, "run.sh"), str(NX), str(NY), str(cores)], env=env,
                         check=True, capture_output=True, text=True).stdout
    line = next(l for l in out.splitlines() if l.startswith("RESULT "))
    kv = dict(re.findall(r'(\w+)=("[^"]*"|\S+)', line))
    return {"loop_seconds": float(kv["loop_s"]), "wall_seconds": float(kv["wall_s"]),
            "max_rss_mb": float(kv["maxrss_MB"]), "entries": int(kv["partner_entries"])}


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
            "entries": s["bonds"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results"))
    ap.add_argument("--reps", type=int, default=int(os.environ.get("REPS", 3)))
    ap.add_argument("--cores", default="1,2")
    args = ap.parse_args()
    peer_dir = find_peer_dir()
    if not os.path.exists(os.path.join(peer_dir, "run.sh")):
        print(f"no LAMMPS deck at {peer_dir} (set PEER_DIR)", file=sys.stderr)
        return 1
    brittle = os.path.join(args.build, "bin", "brittle")
    cores_list = [int(c) for c in args.cores.split(",")]
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with open(os.path.join(args.out, "peer.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["rep", "cores", "code", "loop_seconds", "wall_seconds", "max_rss_mb", "entries", "load_before"])
        for rep in range(args.reps):
            for cores in cores_list:
                for code in CODES:
                    load = os.getloadavg()[0]  # > ~2.2: something else competed for the 2 cores
                    with tempfile.TemporaryDirectory() as tmp:
                        r = (run_lammps(peer_dir, cores, tmp) if code == "lammps"
                             else run_brittle(brittle, cores, tmp, lean=code == "brittle-lean"))
                    rows.append(dict(r, rep=rep, cores=cores, code=code, load=load))
                    w.writerow([rep, cores, code, r["loop_seconds"], r["wall_seconds"], r["max_rss_mb"], r["entries"],
                                f"{load:.2f}"])
                    f.flush()
                    print(f"rep {rep} cores {cores} {code:8s} loop {r['loop_seconds']:8.2f} s  wall {r['wall_seconds']:8.2f} s",
                          flush=True)
    summary = {"case": f"{NX}x{NY}, {STEPS} steps, MODE=paper", "peer_dir": peer_dir, "reps": args.reps,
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
