#!/usr/bin/env python3
"""Crack tips of a damage field, found as brittle finds them (engine/observers/crack_tracker.cpp).

    crack_tips.py DUMP --nx 404 --ny 162 [--threshold 0.35] [--min-branch 0.004]

DUMP: a LAMMPS dump of `id c_damage` sorted by id (in.plate.lmp writes one), atom i + nx j + 1
being node (i, j). Prints JSON: the lasting branches' tips {x, y, path_length} in m (symmetric
frame, longest first) and the shorter side branches' tips ("attempts").

The same steps as find_crack: nodes with D >= threshold outside a horizon of the loaded edges
form the band; path lengths by Dijkstra over 8-connected band nodes from the band nodes within
a horizon (+dx) of the pre-crack tip; tip candidates are nodes farther along than every reached
node within a horizon; candidates are accepted longest first, a side branch counting when it is
at least min_branch_length long beyond its junction with the branches already accepted.
"""
import argparse
import heapq
import json
import math

HORIZON_FACTOR = 4.01
PLATE_LENGTH = 0.1
UNREACHED = math.inf


def read_damage(path, n):
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    damage = [0.0] * n
    for l in lines[start:start + n]:
        ident, d = l.split()[:2]
        damage[int(ident) - 1] = float(d)
    return damage


def find_tips(damage, nx, ny, threshold, min_branch_length):
    dx = PLATE_LENGTH / nx
    radius = max(HORIZON_FACTOR * dx, 2 * dx)
    sym_x = lambda i: (i - 0.5 * (nx - 1)) * dx
    sym_y = lambda j: (j - 0.5 * (ny - 1)) * dx
    pos = lambda n: (sym_x(n % nx), sym_y(n // nx))
    edge = 0.5 * ny * dx - radius
    cracked = [False] * (nx * ny)
    band = []
    for j in range(ny):
        if not abs(sym_y(j)) < edge:
            continue
        for n in range(j * nx, (j + 1) * nx):
            if damage[n] >= threshold:
                cracked[n] = True
                band.append(n)
    if not band:
        return [], []

    # Geodesic distances through the band from the seeds near the pre-crack tip.
    dist = [UNREACHED] * (nx * ny)
    parent = [-1] * (nx * ny)
    queue = []
    seed_radius = radius + dx
    for n in band:
        x, y = pos(n)
        if abs(x) <= seed_radius and abs(y) <= seed_radius:
            dist[n] = math.hypot(x, y)
            heapq.heappush(queue, (dist[n], n))
    diagonal = math.sqrt(2.0) * dx
    while queue:
        d, n = heapq.heappop(queue)
        if d > dist[n]:
            continue
        i, j = n % nx, n // nx
        for dj in (-1, 0, 1):
            for di in (-1, 0, 1):
                if not di and not dj:
                    continue
                i2, j2 = i + di, j + dj
                if not (0 <= i2 < nx and 0 <= j2 < ny):
                    continue
                m = i2 + nx * j2
                if not cracked[m]:
                    continue
                nd = d + (diagonal if di and dj else dx)
                if nd < dist[m]:
                    dist[m], parent[m] = nd, n
                    heapq.heappush(queue, (nd, m))

    reach = int(math.ceil(radius / dx))
    disc = [(di, dj) for dj in range(-reach, reach + 1) for di in range(-reach, reach + 1)
            if (di * di + dj * dj) * dx * dx <= radius * radius]

    def around(n):
        i, j = n % nx, n // nx
        for di, dj in disc:
            i2, j2 = i + di, j + dj
            if 0 <= i2 < nx and 0 <= j2 < ny:
                yield i2 + nx * j2, (di * di + dj * dj) * dx * dx

    candidates = []
    for n in band:
        if dist[n] == UNREACHED:
            continue
        if all(m == n or dist[m] == UNREACHED or not (dist[m] > dist[n] or (dist[m] == dist[n] and m < n))
               for m, _ in around(n)):
            candidates.append(n)
    candidates.sort(key=lambda n: (-dist[n], n))

    def chain_length(frm, to):
        stride, length, anchor, count, n = 3, 0.0, frm, 0, frm
        while n != -1:
            count += 1
            last = n == to or parent[n] == -1
            if count % stride == 0 or last:
                (ax, ay), (bx, by) = pos(anchor), pos(n)
                length += math.hypot(bx - ax, by - ay)
                anchor = n
            if n == to:
                break
            n = parent[n]
        return length

    claimed = [False] * (nx * ny)
    owner_distance = [UNREACHED] * (nx * ny)

    def mark_path(frm, to):
        n = frm
        while n != -1:
            for m, r2 in around(n):
                claimed[m] = True
                owner_distance[m] = min(owner_distance[m], r2)
            if n == to:
                break
            n = parent[n]

    def tip_of(n):
        root = n
        while parent[root] != -1:
            root = parent[root]
        x, y = pos(n)
        return {"x": x, "y": y, "path_length": chain_length(n, -1) + dist[root]}

    tips, attempts = [], []
    for k, tip in enumerate(candidates):
        if k == 0:
            tips.append(tip_of(tip))
            mark_path(tip, -1)
            continue
        if claimed[tip]:
            continue
        chain = [tip]
        while parent[chain[-1]] != -1 and not claimed[chain[-1]]:
            chain.append(parent[chain[-1]])
        while parent[chain[-1]] != -1 and owner_distance[parent[chain[-1]]] < owner_distance[chain[-1]]:
            chain.append(parent[chain[-1]])
        junction = chain[-1]
        if chain_length(tip, junction) >= min_branch_length:
            tips.append(tip_of(tip))
            mark_path(tip, junction)
        else:
            attempts.append(tip_of(tip))
    return tips, attempts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("--nx", type=int, default=404)
    ap.add_argument("--ny", type=int, default=162)
    ap.add_argument("--threshold", type=float, default=0.35)
    ap.add_argument("--min-branch", type=float, default=0.004)
    a = ap.parse_args()
    tips, attempts = find_tips(read_damage(a.dump, a.nx * a.ny), a.nx, a.ny, a.threshold, a.min_branch)
    print(json.dumps({"tips": tips, "attempts": attempts}))


if __name__ == "__main__":
    main()
