#!/usr/bin/env python3
"""`make bench`: every measurement behind reports/performance.md, written to bench/results/.

  micro.json      Google Benchmark: one step for each scalar x order x accumulator, fracture
                  on/off, 1 and 2 threads, the reference kernel, snapshot diagnostics
  paired.json     the ratio targets from paired batches: Kahan / plain, mirrored / search,
                  elastic / fracture, 2 / 1 threads (bench_step.cpp's `paired`)
  runs.csv        whole runs of the Fig. 4a scene (404x162, 46 us) at 1 and 2 threads, and two
                  1-thread runs side by side (the machine's ceiling for the speed-up)
  scaling.csv     cost per step and peak memory for 203, 404, 803 and 1603-wide grids
  mpi.csv         1 rank x 2 threads against 2 ranks x 1 thread (mpirun), alternating, on 404x162
                  and 1603x642: loop seconds, rank 0's halo, gather and samples' seconds
  rank_memory.csv every rank's peak resident memory on 1603x642 at 1, 2, 4 and 8 ranks and on
                  6403x2562 at 1 and 2, beside `brittle check --ranks N`'s model
  machine.json    CPU, cores, date, compiler flags, commit

Runs alternate between configurations (1, 2, 1, 2 threads ...), so that a slow spell on this
shared machine hits all of them alike; the report takes medians. Standard library only.
"""
import argparse
import csv
import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG4A = os.path.join(REPO, "studies", "scenes", "fig4a.json")
# The paper's grids (docs/problem.md) and one finer, all with the 0.1 x 0.04 m aspect.
GRIDS = [(203, 82), (404, 162), (803, 322), (1603, 642)]
# 400 steps of 12.5 ns (half the benchmark's dt: the 1603-wide grid's stability bound is 17 ns;
# a step costs the same whatever dt is): long enough to time, loads everywhere, the first breaks.
SCALING_TIME_STEP = 1.25e-8
SCALING_END_TIME = 400 * SCALING_TIME_STEP


def timed_run(brittle, overrides, threads, workdir, launcher=()):
    """One `brittle run` of Fig. 4a under /usr/bin/time -v (and `launcher`, e.g. mpirun); the summary
    plus peak RSS."""
    out = os.path.join(workdir, "run")
    time_file = os.path.join(workdir, "time.txt")
    cmd = ["/usr/bin/time", "-v", "-o", time_file, *launcher, brittle, "run", FIG4A, "--out", out,
           "--threads", str(threads), "--force", "--quiet"]
    for key, value in overrides:
        cmd += ["--set", f"{key}={value}"]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "fig4a.summary.json")) as f:
        summary = json.load(f)
    with open(time_file) as f:
        rss_kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", f.read()).group(1))
    return summary, rss_kb


def side_by_side_runs(brittle, workdir):
    """Two 1-thread runs of Fig. 4a at the same time, one per core: the machine's own ceiling
    for the 2-thread speed-up at that moment (see bench_step.cpp's side_by_side)."""
    procs, outs = [], []
    for k in range(2):
        out = os.path.join(workdir, f"copy{k}")
        outs.append(out)
        procs.append(subprocess.Popen([brittle, "run", FIG4A, "--out", out, "--threads", "1", "--force", "--quiet"],
                                      stdout=subprocess.DEVNULL))
    for p in procs:
        if p.wait() != 0:
            raise subprocess.CalledProcessError(p.returncode, "brittle run (side by side)")
    summaries = []
    for out in outs:
        with open(os.path.join(out, "fig4a.summary.json")) as f:
            summaries.append(json.load(f))
    return summaries


# 1 x 2 against 2 x 1: the Fig. 4a scene on these grids, 400 steps of the scaling runs' time step,
# its outputs kept (energies every 1 us, crack and mirror samples every 0.5 us) but no snapshot.
MPI_GRIDS = [(404, 162), (1603, 642)]
MPIRUN = ["mpirun", "--oversubscribe", "--mca", "mpi_yield_when_idle", "1", "-x", "OMP_WAIT_POLICY=PASSIVE"]


def mpi_rows(brittle, out_dir, reps, grids):
    """mpi.csv: each grid, 1 rank x 2 threads then 2 ranks x 1 thread (the order swapped every other
    repetition), the summaries' loop seconds and rank 0's communication seconds."""
    mpirun = MPIRUN + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    with open(os.path.join(out_dir, "mpi.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["rep", "nx", "ny", "nodes", "ranks", "threads", "steps", "loop_seconds", "halo_seconds",
                    "gather_seconds", "sample_seconds", "state_sha256", "load_before"])
        for rep in range(reps):
            for nx, ny in grids:
                for ranks, threads in ((1, 2), (2, 1)) if rep % 2 == 0 else ((2, 1), (1, 2)):
                    overrides = [("grid.nx", nx), ("grid.ny", ny), ("numerics.time_step", SCALING_TIME_STEP),
                                 ("time.end", SCALING_END_TIME), ("outputs.snapshots", "[]")]
                    load = os.getloadavg()[0]
                    with tempfile.TemporaryDirectory() as tmp:
                        s, _ = timed_run(brittle, overrides, threads, tmp, mpirun + ["-np", str(ranks)] if ranks > 1 else [])
                    c = s.get("communication_seconds", {})
                    w.writerow([rep, nx, ny, nx * ny, ranks, threads, s["steps"], s["loop_seconds"], c.get("halo", 0),
                                c.get("gather", 0), c.get("samples", 0), s["state_sha256"], f"{load:.2f}"])
                    f.flush()
                    print(f"  rep {rep} {nx}x{ny} {ranks} x {threads}: {s['loop_seconds']:.2f} s loop", flush=True)


# Memory per rank: the Fig. 4a scene for 20 steps (set-up, families and buffers at their largest,
# no snapshot) on 1603 x 642 at each rank count, oversubscribed past the cores, and on 6403 x 2562
# (16.4 M nodes, the next grid but one of Fig. 7's convergence) at 1 and 2 ranks; each rank under
# its own /usr/bin/time, so every rank's peak resident set is measured, beside what
# `brittle check --ranks N` predicts for it (scene/rank_memory.hpp). The time step is the
# scaling runs' scaled with dx, under each grid's stability bound (a step costs the same).
MEMORY_RUNS = [((1603, 642), (1, 2, 4, 8)), ((6403, 2562), (1, 2))]


def rank_memory_rows(brittle, out_dir):
    """rank_memory.csv: nx, ny, ranks, rank, max_rss_kb, model_kb (memory, not time: load does not matter)."""
    mpirun = MPIRUN + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    with open(os.path.join(out_dir, "rank_memory.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["nx", "ny", "nodes", "ranks", "rank", "max_rss_kb", "model_kb"])
        for (nx, ny), rank_counts in MEMORY_RUNS:
            dt = SCALING_TIME_STEP * 1603 / nx
            sets = ["--set", f"grid.nx={nx}", "--set", f"grid.ny={ny}", "--set", f"numerics.time_step={dt}",
                    "--set", f"time.end={20 * dt}", "--set", "outputs.snapshots=[]"]
            for ranks in rank_counts:
                model = json.loads(subprocess.run([brittle, "check", FIG4A, *sets, "--json", "--ranks", str(ranks)],
                                                  check=True, capture_output=True, text=True).stdout)["memory_per_rank"]
                with tempfile.TemporaryDirectory() as tmp:
                    run = [brittle, "run", FIG4A, "--out", os.path.join(tmp, "run"), "--threads", "1", "--force", "--quiet", *sets]
                    # OMPI_COMM_WORLD_RANK names each rank's file (a plain run is rank 0).
                    wrapped = ["sh", "-c", f'exec /usr/bin/time -f %M -o {tmp}/rss.${{OMPI_COMM_WORLD_RANK:-0}} "$@"', "sh", *run]
                    subprocess.run((mpirun + ["-np", str(ranks)] if ranks > 1 else []) + wrapped, check=True,
                                   stdout=subprocess.DEVNULL)
                    for rank in range(ranks):
                        with open(os.path.join(tmp, f"rss.{rank}")) as g:
                            rss = int(g.read().split()[-1])
                        predicted = model["rank0_bytes"] if rank == 0 else model["other_rank_bytes"]
                        w.writerow([nx, ny, nx * ny, ranks, rank, rss, round(predicted / 1024)])
                print(f"  {nx}x{ny} on {ranks} rank(s): memory measured", flush=True)


def machine_info(brittle):
    info = {"date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "cores": os.cpu_count(), "platform": platform.platform()}
    try:
        lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        info["cpu"] = re.search(r"Model name:\s*(.*)", lscpu).group(1).strip()
    except (OSError, AttributeError):
        info["cpu"] = platform.processor()
    caches = {}  # as the C library reports them (this VM's lscpu and sysfs list none)
    for name, var in (("L1d", "LEVEL1_DCACHE_SIZE"), ("L2", "LEVEL2_CACHE_SIZE"), ("L3", "LEVEL3_CACHE_SIZE")):
        try:
            size = int(subprocess.run(["getconf", var], capture_output=True, text=True).stdout.strip() or 0)
        except (OSError, ValueError):
            size = 0
        if size:
            caches[name] = f"{size // 1024} KiB" if size < 2**20 else f"{size // 2**20} MiB"
    info["caches"] = caches
    with open("/proc/cpuinfo") as f:
        flags = re.search(r"^flags\s*:(.*)$", f.read(), re.M)
    info["avx512f"] = bool(flags and " avx512f" in flags.group(1))
    with tempfile.TemporaryDirectory() as tmp:  # provenance of the build under test
        summary, _ = timed_run(brittle, [("time.end", "2.5e-7"), ("outputs.snapshots", "[]")], 1, tmp)
    info["provenance"] = summary["provenance"]
    return info


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results"))
    ap.add_argument("--reps", type=int, default=5, help="repetitions of every timing (medians reported)")
    ap.add_argument("--skip-micro", action="store_true")
    ap.add_argument("--skip-runs", action="store_true")
    ap.add_argument("--skip-scaling", action="store_true")
    ap.add_argument("--skip-mpi", action="store_true")
    ap.add_argument("--only-mpi", action="store_true", help="the 1 x 2 against 2 x 1 row alone (mpi.csv)")
    ap.add_argument("--only-memory", action="store_true", help="the memory per rank alone (rank_memory.csv)")
    ap.add_argument("--mpi-grids", default="", help="NXxNY,... instead of 404x162,1603x642 (a quick check)")
    ap.add_argument("--micro-filter", default="", help="--benchmark_filter for the micro-benchmarks")
    args = ap.parse_args()
    brittle = os.path.join(args.build, "bin", "brittle")
    bench = os.path.join(args.build, "bin", "brittle_bench_step")
    os.makedirs(args.out, exist_ok=True)

    if args.only_memory:
        rank_memory_rows(brittle, args.out)
        return 0
    if args.only_mpi:
        args.skip_micro = args.skip_runs = args.skip_scaling = True
    else:
        with open(os.path.join(args.out, "machine.json"), "w") as f:
            json.dump(machine_info(brittle), f, indent=2)

    loads = {"start": os.getloadavg()[0]}
    if not args.skip_micro:
        print("micro-benchmarks (one step per configuration) ...", flush=True)
        # Repetitions randomly interleaved across the benchmarks, so a slow spell of the shared
        # machine hits many configurations a little rather than one a lot.
        cmd = [bench, "--benchmark_min_time=0.3", f"--benchmark_repetitions={args.reps}",
               "--benchmark_enable_random_interleaving=true",
               "--benchmark_report_aggregates_only=true", "--benchmark_out_format=json",
               "--benchmark_out=" + os.path.join(args.out, "micro.json")]
        cmd.append("--benchmark_filter=" + (args.micro_filter or "-^paired/"))
        subprocess.run(cmd, check=True)
        loads["after_micro"] = os.getloadavg()[0]
        print("ratios from paired batches (Kahan / plain, mirrored / search, ...) ...", flush=True)
        # Three runs of each, with fresh engines (where their arrays land in memory moves one engine's
        # times by a few %), each long enough for 50-100 pairs of 8-step batches (bench_step.cpp).
        subprocess.run([bench, "--benchmark_filter=^paired/", "--benchmark_min_time=1.2", "--benchmark_repetitions=3",
                        "--benchmark_report_aggregates_only=true", "--benchmark_out_format=json",
                        "--benchmark_out=" + os.path.join(args.out, "paired.json")], check=True)
        loads["after_paired"] = os.getloadavg()[0]

    if not args.skip_runs:
        print("whole runs of fig4a at 1 and 2 threads ...", flush=True)
        with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
            w = csv.writer(f)
            # side_by_side = 1: one of two 1-thread runs that ran at the same time (the ceiling).
            w.writerow(["rep", "threads", "steps", "bonds", "broken_bonds", "loop_seconds", "wall_seconds",
                        "ns_per_bond_update", "max_rss_kb", "state_sha256", "load_before", "side_by_side"])
            for rep in range(args.reps):
                for threads in (1, 2):
                    load = os.getloadavg()[0]
                    with tempfile.TemporaryDirectory() as tmp:
                        s, rss = timed_run(brittle, [], threads, tmp)
                    w.writerow([rep, threads, s["steps"], s["bonds"], s["broken_bonds"], s["loop_seconds"],
                                s["wall_seconds"], s["ns_per_bond_update"], rss, s["state_sha256"], f"{load:.2f}", 0])
                    f.flush()
                    print(f"  rep {rep} threads {threads}: {s['loop_seconds']:.2f} s loop, "
                          f"{s['ns_per_bond_update']:.3f} ns/bond update", flush=True)
                load = os.getloadavg()[0]
                with tempfile.TemporaryDirectory() as tmp:
                    pair = side_by_side_runs(brittle, tmp)
                for s in pair:
                    w.writerow([rep, 1, s["steps"], s["bonds"], s["broken_bonds"], s["loop_seconds"],
                                s["wall_seconds"], s["ns_per_bond_update"], "", s["state_sha256"], f"{load:.2f}", 1])
                f.flush()
                print(f"  rep {rep} two 1-thread runs side by side: "
                      f"{max(s['loop_seconds'] for s in pair):.2f} s loop", flush=True)

    if not args.skip_scaling:
        print("cost per step against grid size ...", flush=True)
        with open(os.path.join(args.out, "scaling.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["rep", "nx", "ny", "nodes", "threads", "steps", "bonds", "loop_seconds",
                        "ms_per_step", "ns_per_bond_update", "max_rss_kb", "load_before"])
            for rep in range(args.reps):
                for nx, ny in GRIDS:
                    for threads in (1, 2):
                        overrides = [("grid.nx", nx), ("grid.ny", ny), ("numerics.time_step", SCALING_TIME_STEP),
                                     ("time.end", SCALING_END_TIME),
                                     ("outputs.energies.every", 0), ("outputs.snapshots", "[]")]
                        load = os.getloadavg()[0]
                        with tempfile.TemporaryDirectory() as tmp:
                            s, rss = timed_run(brittle, overrides, threads, tmp)
                        w.writerow([rep, nx, ny, nx * ny, threads, s["steps"], s["bonds"], s["loop_seconds"],
                                    1e3 * s["loop_seconds"] / s["steps"], s["ns_per_bond_update"], rss, f"{load:.2f}"])
                        f.flush()
                        print(f"  rep {rep} {nx}x{ny} threads {threads}: "
                              f"{1e3 * s['loop_seconds'] / s['steps']:.3f} ms/step, {rss / 1024:.0f} MB", flush=True)
    if not args.skip_mpi and shutil.which("mpirun"):
        print("1 rank x 2 threads against 2 ranks x 1 thread ...", flush=True)
        grids = [tuple(int(v) for v in g.split("x")) for g in args.mpi_grids.split(",")] if args.mpi_grids else MPI_GRIDS
        # `make bench-mpi` measures this row at another time than the rest: its own machine and build.
        with open(os.path.join(args.out, "mpi_machine.json"), "w") as f:
            json.dump(machine_info(brittle), f, indent=2)
        mpi_rows(brittle, args.out, args.reps, grids)
        loads["after_mpi"] = os.getloadavg()[0]
        if not args.only_mpi:
            print("memory per rank ...", flush=True)
            rank_memory_rows(brittle, args.out)
    loads["end"] = os.getloadavg()[0]
    # 1-minute load averages: this machine's 2 cores are shared, a load above ~2.2 during a
    # measurement means another program competed for the cores (the report shows these).
    loads_path = os.path.join(args.out, "loads.json")
    if args.only_mpi and os.path.exists(loads_path):  # keep the full run's loads beside this row's
        with open(loads_path) as f:
            loads = {**json.load(f), "after_mpi": loads.get("after_mpi")}
    with open(loads_path, "w") as f:
        json.dump(loads, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
