#!/usr/bin/env python3
"""Paired A/B of two builds of brittle_bench_step on one step configuration.

  bench/ab_builds.py BENCH_A BENCH_B [--config "double plain search constant 1"] [--pairs 150]

Starts `BENCH --serve CONFIG` for both builds (each builds its engine from the 10-us state once),
both on the same cores, and asks them in turn (A B, then B A) for one batch of 8 steps. Prints the medians and the
median of B / A over the pairs: on this shared machine, medians of separate runs drift by
10-20 % between spells, the ratio of batches 10-40 ms apart does not. Standard library only.
"""
import argparse
import os
import statistics
import subprocess
import sys


def batch(proc):
    """One batch of 8 steps in a serving process: its ns per bond update."""
    proc.stdin.write("batch\n")
    proc.stdin.flush()
    return float(proc.stdout.readline())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_a")
    ap.add_argument("bench_b")
    ap.add_argument("--config", default="double plain search constant 1",
                    help="SCALAR ACCUMULATOR ORDER FRACTURE THREADS (float|double|double-double|stochastic-double, "
                         "plain|kahan, search|mirrored, constant|none)")
    ap.add_argument("--pairs", type=int, default=160)
    ap.add_argument("--spawns", type=int, default=8, help="fresh pairs of processes, each for pairs / spawns pairs")
    ap.add_argument("--cpus", default="0",
                    help="the core(s) both processes run on: the two vCPUs of this VM are not equally fast, and A "
                         "on one and B on the other would compare them")
    args = ap.parse_args()
    threads = int(args.config.split()[-1])
    if threads != 1:
        # One process's OpenMP workers spin after each batch and take the cores from the other.
        sys.exit("ab_builds.py: 1-thread configurations only (compare threads in one process: paired/two_threads_over_one)")
    cpus = {int(c) for c in args.cpus.split(",")}
    times = ([], [])
    for spawn in range(args.spawns):
        # Fresh processes per block: where a process's arrays land in physical memory (cache set
        # conflicts) moves one process's times by a few %, the same for all its batches.
        procs = [subprocess.Popen([b, "--serve"] + args.config.split(), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  text=True, preexec_fn=lambda: os.sched_setaffinity(0, cpus))
                 for b in (args.bench_a, args.bench_b)]
        for p in range(args.pairs // args.spawns):
            order = (0, 1) if p % 2 == 0 else (1, 0)
            got = {k: batch(procs[k]) for k in order}
            for k in (0, 1):
                times[k].append(got[k])
        for proc in procs:
            proc.stdin.close()
            proc.wait()
    ratios = sorted(b / a for a, b in zip(*times))
    q = statistics.quantiles(ratios, n=4)
    print(f"{args.config}: A {statistics.median(times[0]):.4f} B {statistics.median(times[1]):.4f} ns per bond update; "
          f"B / A median {statistics.median(ratios):.4f} (middle half {q[0]:.4f}..{q[2]:.4f}, {len(ratios)} pairs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
