#!/usr/bin/python3
"""The deck's forces against the benchmark's model, computed here independently.

    check_forces.py [--nx 40] [--ny 16] [--jiggle 1e-4] [--lmp lmp]

Writes a plate (make_plate.py) into a temporary folder, runs in.plate.lmp with -var jiggle:
LAMMPS makes the bonds in the reference configuration, moves every node at random by up to
jiggle*dx in x and y, and dumps the forces once. Here the same forces from the model of docs/problem.md:
f_i = sum_j c s (x_j - x_i)/|x_j - x_i| V_j + b_i over the family minus the pre-crack, with
c = 9E/(pi delta^3), V_j = dx^2, b = +-sigma/dx on the outermost rows. LAMMPS's force is a
force density, as this one is. Exit status 1 if the largest difference exceeds 1e-9 of the
largest force: a partial-volume factor (about 10% on the bonds at |xi| = 4 dx), a contact
force, a wrong micromodulus scaling or a missing or extra pre-crack bond would all show.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import make_plate

E, SIGMA = 65.0e9, 12.0e6
HERE = os.path.dirname(os.path.abspath(__file__))


def reference_forces(nx, ny, x, y):
    dx = make_plate.PLATE_LENGTH / nx
    delta = make_plate.HORIZON_FACTOR * dx
    c = 9.0 * E / (np.pi * delta ** 3)
    fx, fy = np.zeros(nx * ny), np.zeros(nx * ny)
    entries = 0
    for di, dj in make_plate.family_offsets(make_plate.HORIZON_FACTOR):
        p, q = make_plate.bonds_of(nx, ny, di, dj)
        keep = ~make_plate.crosses(nx, ny, p, q)
        p, q = p[keep], q[keep]
        entries += len(p)
        xi = np.hypot(di, dj) * dx
        ex, ey = x[q] - x[p], y[q] - y[p]
        r = np.hypot(ex, ey)
        t = c * (r - xi) / xi / r * dx * dx
        np.add.at(fx, p, t * ex)
        np.add.at(fy, p, t * ey)
    return fx, fy, entries


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=40)
    ap.add_argument("--ny", type=int, default=16)
    ap.add_argument("--jiggle", type=float, default=1e-4)
    ap.add_argument("--lmp", default="lmp")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="brittle-peer-forces-") as work:
        make_plate.write(a.nx, a.ny, work)
        shutil.copy(os.path.join(HERE, "in.plate.lmp"), work)
        subprocess.run([a.lmp, "-in", "in.plate.lmp", "-log", "log.lammps", "-screen", "none",
                        "-var", "jiggle", str(a.jiggle), "-var", "dump", "forces.txt"], cwd=work, check=True)
        d = np.loadtxt(os.path.join(work, "forces.txt"), skiprows=9)
    ids, x, y, fx, fy, fz = d[:, 0].astype(int), d[:, 1], d[:, 2], d[:, 3], d[:, 4], d[:, 5]
    assert np.array_equal(ids, np.arange(1, a.nx * a.ny + 1))
    rx, ry, entries = reference_forces(a.nx, a.ny, x, y)
    scale = np.hypot(rx, ry).max()  # of the bond forces: the body force alone is no test
    row = np.arange(a.nx * a.ny) // a.nx
    ry[row == a.ny - 1] += SIGMA / (make_plate.PLATE_LENGTH / a.nx)
    ry[row == 0] -= SIGMA / (make_plate.PLATE_LENGTH / a.nx)
    err = max(np.abs(fx - rx).max(), np.abs(fy - ry).max(), np.abs(fz).max()) / scale
    print(f"{a.nx}x{a.ny}, jiggle {a.jiggle} dx: {entries} family entries, largest bond force {scale:.4e}, "
          f"largest difference / largest bond force {err:.2e}")
    return 0 if err <= 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
