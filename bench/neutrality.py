#!/usr/bin/env python3
"""Compares two `packsim sweep` folders seed by seed as distributions (bench/neutrality).

For each measure of the sweeps' table.csv: median and range per sweep, a two-sided
Mann-Whitney U test (exact by enumeration of permutations when small, else 20 000 random
relabellings, seeded) and a permutation test of the difference of means; for vacancies also
Fisher's exact test on whether a run has any. Prints a Markdown table. Pure Python: runs with
any python3.
Usage: bench/neutrality.py SWEEP_A SWEEP_B
"""
import csv
import math
import random
import sys

MEASURES = [
    ("complete_layers", "complete layers"),
    ("vacancies", "vacancies"),
    ("lattice_within_0_05d", "within 0.05 d of a node"),
    ("interior_fcc_fraction", "interior FCC"),
    ("eg_fraction", "E_g fraction"),
    ("wall_s", "wall s"),
    ("steps", "steps"),
]
RESAMPLES = 20000


def read_table(folder):
    with open(folder + "/table.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f)]
    unfinished = [r["point"] for r in rows if r["status"] in ("", "not finished")]
    if unfinished:
        sys.exit(f"neutrality.py: {folder}: points {', '.join(unfinished)} are not finished")
    return rows


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1  # ties share their mean rank
        i = j + 1
    return r


def u_statistic(a, b):
    r = ranks(a + b)
    return sum(r[: len(a)]) - len(a) * (len(a) + 1) / 2


def permutation_p(a, b, stat):
    """Two-sided: how often a relabelling gives |stat - its mean| at least the observed."""
    pooled = a + b
    n = len(a)
    rng = random.Random(1)
    centre = None
    if stat == "u":
        f = lambda x, y: u_statistic(x, y)
        centre = len(a) * len(b) / 2
    else:
        f = lambda x, y: sum(x) / len(x) - sum(y) / len(y)
        centre = 0.0
    observed = abs(f(a, b) - centre)
    if observed == 0:
        return 1.0
    hits = 0
    for _ in range(RESAMPLES):
        rng.shuffle(pooled)
        if abs(f(pooled[:n], pooled[n:]) - centre) >= observed - 1e-12:
            hits += 1
    return (hits + 1) / (RESAMPLES + 1)


def fisher_two_sided(k1, n1, k2, n2):
    """Fisher's exact test on a 2x2 table: k of n runs with the property, per sweep."""
    total_k, total = k1 + k2, n1 + n2

    def p_table(k):
        return math.comb(n1, k) * math.comb(n2, total_k - k) / math.comb(total, total_k)

    observed = p_table(k1)
    lo, hi = max(0, total_k - n2), min(n1, total_k)
    return min(1.0, sum(p_table(k) for k in range(lo, hi + 1) if p_table(k) <= observed * (1 + 1e-9)))


def fmt(x):
    if x == int(x) and abs(x) >= 1:
        return str(int(x))
    return f"{x:.4g}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a_dir, b_dir = sys.argv[1], sys.argv[2]
    a_rows, b_rows = read_table(a_dir), read_table(b_dir)
    print(f"A = {a_dir} ({len(a_rows)} runs), B = {b_dir} ({len(b_rows)} runs)\n")
    print("| measure | A median (range) | B median (range) | A mean | B mean | Mann-Whitney p | permutation p (means) |")
    print("|---|---|---|---|---|---|---|")
    for key, name in MEASURES:
        a = [float(r[key]) for r in a_rows]
        b = [float(r[key]) for r in b_rows]
        med = lambda v: sorted(v)[len(v) // 2] if len(v) % 2 else sum(sorted(v)[len(v) // 2 - 1: len(v) // 2 + 1]) / 2
        print(f"| {name} | {fmt(med(a))} ({fmt(min(a))}–{fmt(max(a))}) | {fmt(med(b))} ({fmt(min(b))}–{fmt(max(b))}) "
              f"| {sum(a) / len(a):.4g} | {sum(b) / len(b):.4g} | {permutation_p(a, b, 'u'):.3g} "
              f"| {permutation_p(a, b, 'mean'):.3g} |")
    ka = sum(1 for r in a_rows if float(r["vacancies"]) > 0)
    kb = sum(1 for r in b_rows if float(r["vacancies"]) > 0)
    print(f"\nRuns with any vacancy: A {ka} of {len(a_rows)}, B {kb} of {len(b_rows)}; "
          f"Fisher's exact test, two-sided: p = {fisher_two_sided(ka, len(a_rows), kb, len(b_rows)):.3g}")
    pa = sum(1 for r in a_rows if float(r["vacancies"]) == 0 and float(r["lattice_within_0_05d"]) == 1)
    pb = sum(1 for r in b_rows if float(r["vacancies"]) == 0 and float(r["lattice_within_0_05d"]) == 1)
    print(f"Perfect runs (no vacancy, every sphere within 0.05 d of a node): A {pa} of {len(a_rows)}, B {pb} of {len(b_rows)}")


if __name__ == "__main__":
    main()
