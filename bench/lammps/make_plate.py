#!/usr/bin/python3
"""Write the LAMMPS input files of the paper's plate (docs/problem.md) for bench/lammps/in.plate.lmp.

    make_plate.py [--nx 404] [--ny 162] [--out DIR]

Writes DIR/plate.data (read_data: one layer of nx*ny particles, atom_style peri) and
DIR/plate.lmp (variables nx, ny, dx and the `neigh_modify exclude` lines of the pre-crack),
and prints one line of JSON: the grid, the number of atom types, the pre-crack bonds and the
family entries LAMMPS must report as "total # of bonds".

Grid: node (i, j) sits at the symmetric frame's x = (i - (nx-1)/2) dx, y = (j - (ny-1)/2) dx,
z = 0, and is atom i + nx j + 1 (so a dump sorted by id is brittle's node order).

Pre-crack: LAMMPS's fix PERI_NEIGH makes every pair within the horizon a bond when the first
run starts, from its neighbour list, and pair-wise exclusions (`neigh_modify exclude type I J`)
apply to that list too. So a bond that must never exist is a pair whose type pair is excluded.
The rule (a bond crossing y = 0 at x <= 0 is never created) is decided on the indices in exact
integers, as engine/discretization/precrack.hpp does. The types follow from the rule itself:
a node none of whose bonds crosses is type 1; a node above (below) the line all of whose bonds
to the other side cross is type 2 (3); every other node ("mixed": both kinds of bond to the
other side, only near the tip) gets a type of its own. Then whether a bond crosses is a
function of its two types: a type-1 end says no, a type-2 or type-3 end says yes (two such
ends are never partners unless the bond crosses), and two mixed ends name the bond itself.
The script checks this over every bond of the grid, so the exclude list cuts exactly the
crossing bonds, and counts the family entries that remain.
"""
import argparse
import json
import os

import numpy as np

HORIZON_FACTOR = 4.01  # docs/problem.md: delta = 4.01 dx
PLATE_LENGTH = 0.1     # m
DENSITY = 2235.0       # kg/m^3, Duran 50


def family_offsets(m):
    """Offsets (di, dj) != 0 with |(di, dj)| <= m (in dx): the family of an interior node."""
    r = int(np.floor(m))
    return [(di, dj) for dj in range(-r, r + 1) for di in range(-r, r + 1)
            if (di, dj) != (0, 0) and di * di + dj * dj <= m * m]


def bonds_of(nx, ny, di, dj):
    """Flat indices (p, q) of every in-grid pair q = p + (di, dj)."""
    i = np.arange(max(0, -di), min(nx, nx - di))
    j = np.arange(max(0, -dj), min(ny, ny - dj))
    ii, jj = np.meshgrid(i, j)
    p = (ii + nx * jj).ravel()
    return p, p + di + nx * dj


def crosses(nx, ny, p, q):
    """True where bond p-q crosses y = 0 at x <= 0 (twice the coordinates, in dx: integers)."""
    xp, yp = 2 * (p % nx) - (nx - 1), 2 * (p // nx) - (ny - 1)
    xq, yq = 2 * (q % nx) - (nx - 1), 2 * (q // nx) - (ny - 1)
    # x* = xp + (xq - xp) yp / (yp - yq) <= 0, times (yp - yq) > 0 when P is the upper end.
    c = xq * yp - xp * yq
    return np.where(yp > 0, (yq < 0) & (c <= 0), (yq > 0) & (c >= 0))


def plate(nx, ny):
    if ny % 2 or nx < 1:
        raise SystemExit("make_plate.py: ny must be even (no node on the crack line), nx >= 1")
    n = nx * ny
    offsets = family_offsets(HORIZON_FACTOR)
    bonds = [bonds_of(nx, ny, di, dj) for di, dj in offsets]
    cut = [crosses(nx, ny, p, q) for p, q in bonds]
    # Per node: bonds to the other side of the line that cross, and that do not.
    upper = np.arange(n) // nx >= ny // 2
    n_cut = np.zeros(n, np.int64)
    n_across_kept = np.zeros(n, np.int64)
    for (p, q), c in zip(bonds, cut):
        np.add.at(n_cut, p[c], 1)
        across = upper[p] != upper[q]
        np.add.at(n_across_kept, p[across & ~c], 1)
    types = np.ones(n, np.int64)
    all_cut = (n_cut > 0) & (n_across_kept == 0)
    types[all_cut & upper] = 2
    types[all_cut & ~upper] = 3
    mixed = np.flatnonzero((n_cut > 0) & (n_across_kept > 0))
    types[mixed] = 4 + np.arange(len(mixed))
    ntypes = 3 + len(mixed)
    # The exclude list: every type pair of a crossing bond; then no kept bond may share one.
    excluded = np.zeros((ntypes + 1, ntypes + 1), bool)
    for (p, q), c in zip(bonds, cut):
        excluded[types[p[c]], types[q[c]]] = True
    entries = 0
    for (p, q), c in zip(bonds, cut):
        if not np.array_equal(excluded[types[p], types[q]], c):
            raise SystemExit("make_plate.py: the type pairs do not separate crossing from kept bonds")
        entries += int(np.count_nonzero(~c))
    pairs = sorted({(min(a, b), max(a, b)) for a, b in zip(*np.nonzero(excluded))})
    precrack_bonds = sum(int(np.count_nonzero(c)) for c in cut) // 2  # seen from both ends
    return types, ntypes, pairs, entries, precrack_bonds


def write(nx, ny, out):
    types, ntypes, pairs, entries, precrack_bonds = plate(nx, ny)
    dx = PLATE_LENGTH / nx
    os.makedirs(out, exist_ok=True)
    idx = np.arange(nx * ny)
    x = (idx % nx - 0.5 * (nx - 1)) * dx
    y = (idx // nx - 0.5 * (ny - 1)) * dx
    with open(os.path.join(out, "plate.data"), "w") as f:
        f.write(f"benchmark plate {nx}x{ny}, symmetric frame, one layer of thickness dx (make_plate.py)\n\n")
        f.write(f"{nx * ny} atoms\n{ntypes} atom types\n\n")
        f.write(f"{-0.5 * nx * dx:.17g} {0.5 * nx * dx:.17g} xlo xhi\n")
        f.write(f"{-0.5 * ny * dx:.17g} {0.5 * ny * dx:.17g} ylo yhi\n")
        f.write(f"{-0.5 * dx:.17g} {0.5 * dx:.17g} zlo zhi\n\n")
        # atom_style peri: id type volume density x y z; volume dx^2 * thickness dx.
        f.write("Atoms # peri\n\n")
        volume = f"{dx * dx * dx:.17g}"
        f.writelines(f"{k + 1} {t} {volume} {DENSITY:g} {xk:.17g} {yk:.17g} 0\n"
                     for k, (t, xk, yk) in enumerate(zip(types, x, y)))
    with open(os.path.join(out, "plate.lmp"), "w") as f:
        f.write(f"# written by make_plate.py --nx {nx} --ny {ny}\n")
        f.write(f"variable nx equal {nx}\nvariable ny equal {ny}\nvariable dx equal {dx:.17g}\n")
        f.write(f"# pre-crack: {precrack_bonds} bonds cross y = 0 at x <= 0; {len(pairs)} type pairs hold them\n")
        f.writelines(f"neigh_modify exclude type {a} {b}\n" for a, b in pairs)
    return dict(nx=nx, ny=ny, dx=dx, atom_types=ntypes, excluded_type_pairs=len(pairs),
                precrack_bonds=precrack_bonds, family_entries=entries)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=404)
    ap.add_argument("--ny", type=int, default=162)
    ap.add_argument("--out", default=".")
    a = ap.parse_args()
    print(json.dumps(write(a.nx, a.ny, a.out)))


if __name__ == "__main__":
    main()
