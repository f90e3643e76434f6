#!/usr/bin/env python3
"""pick_sites.py BED_DUMP [COUNT] [SEED] -- struck spheres for a knock study, drawn at random.

From the bed (a packsim LAMMPS dump with the `wall` column, e.g. a run's packing.dump),
keeps the spheres that could leave a buried vacancy if knocked: within 4 sizes below the
bed's 97th height percentile (the surface, not the edge chains that run ahead of it) and at
least half a size below it; touching no wall; with a sphere resting on them (a neighbour
within 1.05 sizes, more than half a size higher); and with fewer than four neighbours in
their own layer, so that a node beside them is open. Prints the number kept on stderr and
COUNT of them (default 10, random.seed(SEED), default 1) as "id x y" lines on stdout: the
--target and the x, y of --drop for bench/knock-study/run. Python 3 standard library.
"""
import random
import sys

import bed_neighbours
from lammps_text import last_frame


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) > 1 else 2
    count = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    spheres = [(int(r["id"]), float(r["x"]), float(r["y"]), float(r["z"]), int(float(r["wall"])), 2 * float(r["radius"]))
               for r in last_frame(sys.argv[1])[1]]
    size = spheres[0][5]
    heights = sorted(s[3] for s in spheres)
    surface = heights[int(0.97 * len(heights))]
    near_surface = {s for s in spheres if surface - 4 * size < s[3] <= surface - 0.5 * size}
    points = [s[1:4] for s in spheres]
    near = bed_neighbours.neighbours(points, size)
    covered = bed_neighbours.covered(points, size, near)
    kept = []
    for k, s in enumerate(spheres):
        if s not in near_surface or s[4] or k not in covered:
            continue
        in_layer = sum(1 for j in near[k] if abs(spheres[j][3] - s[3]) < 0.1 * size)
        if in_layer < 4:
            kept.append(s)
    print(f"{len(kept)} spheres qualify", file=sys.stderr)
    random.seed(seed)
    for s in random.sample(kept, min(count, len(kept))):
        print(s[0], s[1], s[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
