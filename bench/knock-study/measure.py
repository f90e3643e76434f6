#!/usr/bin/env python3
"""measure.py OUT ENGINE... -- outcome of every drop of a knock study, per engine.

Reads OUT/region.dump (the cut bed: ids 1..n in cut order, columns `dynamic` and `bed_id`),
OUT/drops.csv and, per engine, OUT/ENGINE/relaxed.dump and OUT/ENGINE/drop_K.dump (the cut
bed's spheres with the same ids, then the projectile as id n+1). For each drop:
  target_move_d  how far the struck sphere ended from where it was after relaxing (sizes)
  hops           moving bed spheres that ended more than 0.5 size from there (one node
                 spacing is 1 size: such a sphere left its node)
  covered_hops   those of them that had a sphere resting on them (a neighbour within 1.05
                 sizes, more than half a size higher) in the relaxed bed: a covered sphere
                 that leaves its node can leave a buried vacancy
  knocked        1 when the struck sphere is among them
Prints one summary row per engine and writes OUT/ENGINE/drops.csv. Python 3 standard library.
"""
import csv
import math
import sys

import bed_neighbours
from lammps_text import last_frame


def read_dump(path):
    """{id: (x, y, z, {column: value})} of the last frame of a LAMMPS text dump."""
    return {int(r["id"]): (float(r["x"]), float(r["y"]), float(r["z"]), r) for r in last_frame(path)[1]}


def main():
    if len(sys.argv) < 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) > 1 else 2
    out, engines = sys.argv[1], sys.argv[2:]
    region = read_dump(f"{out}/region.dump")
    size = 2 * float(next(iter(region.values()))[3]["radius"])
    with open(f"{out}/target.txt") as f:
        target_bed_id = int(f.read().split()[0])
    cut_of_bed = {int(float(a[3]["bed_id"])): i for i, a in region.items()}
    target = cut_of_bed[target_bed_id]
    moving = [i for i, a in region.items() if float(a[3]["dynamic"]) > 0]
    with open(f"{out}/drops.csv") as f:
        drops = list(csv.DictReader(f))
    print(f"{'engine':10} {'drops':>5} {'knocked':>7} {'mean hops':>9} {'drops with hops':>15} "
          f"{'covered hops':>12} {'relax drift max d':>17}")
    for engine in engines:
        relaxed = read_dump(f"{out}/{engine}/relaxed.dump")
        drift = max(math.dist(relaxed[i][:3], region[i][:3]) for i in moving) / size
        ids = sorted(relaxed)
        points = [relaxed[i][:3] for i in ids]
        covered = {ids[k] for k in bed_neighbours.covered(points, size, bed_neighbours.neighbours(points, size))}
        rows = []
        for d in drops:
            final = read_dump(f"{out}/{engine}/drop_{d['k']}.dump")
            moved = {i: math.dist(final[i][:3], relaxed[i][:3]) / size for i in moving}
            hopped = sorted(int(float(region[i][3]["bed_id"])) for i, m in moved.items() if m > 0.5)
            rows.append({"k": d["k"], "dx_d": d["dx_d"], "dy_d": d["dy_d"],
                         "target_move_d": f"{moved[target]:.4f}", "hops": len(hopped),
                         "covered_hops": sum(1 for i, m in moved.items() if m > 0.5 and i in covered),
                         "knocked": int(moved[target] > 0.5), "hopped_bed_ids": " ".join(map(str, hopped))})
        with open(f"{out}/{engine}/drops.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        n = len(rows)
        print(f"{engine:10} {n:5d} {sum(r['knocked'] for r in rows):7d} "
              f"{sum(r['hops'] for r in rows) / n:9.2f} {sum(r['hops'] > 0 for r in rows):15d} "
              f"{sum(r['covered_hops'] for r in rows):12d} {drift:17.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
