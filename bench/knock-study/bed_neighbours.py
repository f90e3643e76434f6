"""bed_neighbours.py -- touching neighbours in a bed of equal spheres, for the knock-study scripts.

neighbours(points, size): for each index of `points` ((x, y, z) in metres), the indices of
the points within TOUCH sizes of it. covered(points, size, near): the indices with one of
those neighbours more than half a size higher, i.e. with a sphere resting on them.
Python 3 standard library.
"""
import math

TOUCH = 1.05  # sizes: touching, with room for the bed's small overlaps and gaps


def neighbours(points, size):
    cell = TOUCH * size  # no wider than a cell, so every neighbour is in the 27 cells around

    def key(p):
        return tuple(math.floor(c / cell) for c in p)

    cells = {}
    for i, p in enumerate(points):
        cells.setdefault(key(p), []).append(i)
    near = {}
    for i, p in enumerate(points):
        cx, cy, cz = key(p)
        near[i] = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                   for j in cells.get((cx + dx, cy + dy, cz + dz), ())
                   if j != i and math.dist(p, points[j]) < TOUCH * size]
    return near


def covered(points, size, near):
    return {i for i, js in near.items() if any(points[j][2] - points[i][2] > 0.5 * size for j in js)}
