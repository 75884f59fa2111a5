#!/usr/bin/env python3
"""Writes reference/golden_hashes.json: the state_sha256 of a few short runs, pinned.

These are regression checks, not physics: the physics is checked by closed forms, sums and
symmetries elsewhere, and the two kernels are compared bit for bit. What neither catches is a
change that moves the bits of both kernels alike (the law constants, the integrator, the
pre-crack, the stencil order); tests/run/test_golden_hashes.cpp reruns every entry and demands
the same final state. Anything that changes the arithmetic of a default run moves them; a
commit that regenerates this file must say why the bits moved.

Usage (BRITTLE: the binary of the build whose bits are the contract):
  python3 scripts/make-golden-hashes.py BRITTLE > reference/golden_hashes.json
"""
import json
import os
import subprocess
import sys
import tempfile

COARSE = ["grid.nx=203", "grid.ny=82"]
# No snapshot and no energy samples: the final state does not depend on what is recorded,
# and the runs stay short. Each end time is past the first break, so the break path is pinned.
QUIET = ["outputs.snapshots=[]", "outputs.energies.every=0"]
FIG4A = "studies/scenes/fig4a.json"

RUNS = [
    ("fig4a-coarse-double", FIG4A, COARSE + ["time.end=1e-5"],
     "Fig. 4a on the coarse grid, the benchmark's arithmetic, 400 steps (first breaks before 4 us)"),
    ("fig4a-coarse-float", FIG4A, COARSE + ["time.end=1e-5", "numerics.scalar=float"],
     "the same in float"),
    ("fig4a-coarse-long-double", FIG4A, COARSE + ["time.end=4e-6", "numerics.scalar=long double"],
     "the same in long double, to 4 us (160 steps, past the first breaks): x87 arithmetic is slow"),
    ("fig4a-coarse-kahan-mirrored-biased", FIG4A,
     COARSE + ["time.end=1e-5", "numerics.accumulator=kahan", "numerics.order=mirrored", "grid.frame=biased"],
     "the other accumulator, family order and frame in one run"),
    ("fig4c-coarse-5us", "studies/scenes/fig4c.json", COARSE + ["time.end=5e-6"],
     "Fig. 4c (27 MPa, constant s0) on the coarse grid to 5 us: thousands of breaks"),
    ("fig9b-coarse-5us", "studies/scenes/fig9b.json", COARSE + ["time.end=5e-6"],
     "Fig. 9b (27 MPa, damage-dependent s_crit, eq. 11) on the coarse grid to 5 us: the same "
     "load as fig4c-coarse-5us with the other law, so its breaks differ from that entry's"),
    ("fig4a-coarse-stochastic-double", FIG4A, COARSE + ["time.end=1e-5", "numerics.rounding=stochastic", "numerics.rounding_seed=1"],
     "fig4a-coarse-double with stochastic rounding, seed 1: its draws are pinned, and a build without "
     "packs (make test-portable) must give the packs' bits"),
    ("fig4a-coarse-stochastic-float", FIG4A,
     COARSE + ["time.end=1e-5", "numerics.scalar=float", "numerics.rounding=stochastic", "numerics.rounding_seed=2"],
     "the same in float, seed 2"),
]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    brittle = sys.argv[1]
    version = subprocess.run([brittle, "--version"], check=True, capture_output=True, text=True).stdout.strip()
    entries = []
    with tempfile.TemporaryDirectory(prefix="golden-") as out:
        for name, scene, sets, why in RUNS:
            command = [brittle, "run", scene, "--out", out, "--threads", "1", "--quiet", "--set", f"name={name}"]
            for s in sets + QUIET:
                command += ["--set", s]
            subprocess.run(command, check=True)
            with open(os.path.join(out, name + ".summary.json")) as f:
                summary = json.load(f)
            shown = " ".join(f"--set '{s}'" if " " in s else f"--set {s}" for s in sets + QUIET)
            entries.append({
                "name": name,
                "scene": scene,
                "set": sets + QUIET,
                "steps": summary["steps"],
                "broken_bonds": summary["broken_bonds"],
                "state_sha256": summary["state_sha256"],
                "comment": f"{why}. Made by `brittle run {scene} --set name={name} {shown} --threads 1` "
                           f"with {version}, packs {summary['provenance']['packs']}",
            })
    json.dump({"comment": __doc__.split("\n\n")[1].replace("\n", " "), "runs": entries}, sys.stdout, indent=2)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
