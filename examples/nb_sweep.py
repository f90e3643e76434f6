#!/usr/bin/env python3
"""Defects against the batch size N_B (the paper's Fig. A4b), as one would do it in a notebook.

Runs the default scenario (spheres dropped into the HSP) for several batch sizes and seeds with
packsim.sweep, then plots the defect percentage of every run against N_B with matplotlib.

    PYTHONPATH=build/python python3 examples/nb_sweep.py --out runs/nb-example
    PYTHONPATH=build/python python3 examples/nb_sweep.py --quick --out /tmp/nb   # a few seconds

Finished runs are kept in OUT/points/ and never run again, so a second call only replots.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # write a file; no display needed
import matplotlib.pyplot as plt
import numpy as np

import packsim

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="runs/nb-example", help="campaign folder (default runs/nb-example)")
    parser.add_argument("--count", type=int, default=600, help="spheres per run (default 600)")
    parser.add_argument("--seeds", type=int, default=3, help="seeds per batch size (default 3)")
    parser.add_argument("--batches", default="1,2,5,10,20", help="the N_B values (default 1,2,5,10,20)")
    parser.add_argument("--jobs", type=int, default=None, help="runs at a time (default: one per core)")
    parser.add_argument("--quick", action="store_true", help="60 spheres, N_B 1 and 5, 2 seeds")
    args = parser.parse_args()
    count, seeds, batches = args.count, args.seeds, [int(b) for b in args.batches.split(",")]
    if args.quick:
        count, seeds, batches = 60, 2, [1, 5]

    sweep = packsim.sweep(scenario=ROOT / "scenarios" / "hsp-spheres.toml", vary={"feed.batch": batches},
                          seeds=seeds, set={"particles.count": count}, out=args.out, jobs=args.jobs)
    table = sweep.table
    nb, defects = table["feed.batch"], table["defect_percent"]

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(nb, defects, "o", mfc="none", label="one run")
    means = [np.nanmean(defects[nb == b]) for b in batches]
    ax.plot(batches, means, "-", color="k", lw=1, label="mean over seeds")
    ax.set_xscale("log")
    ax.set_xticks(batches, [str(b) for b in batches])
    ax.minorticks_off()
    ax.set_xlabel("batch size $N_B$")
    ax.set_ylabel("defects (% of nodes)")
    ax.set_title(f"{count} spheres in the HSP, {seeds} seeds each")
    ax.legend(frameon=False)
    fig.tight_layout()
    png = Path(sweep.out) / "defects_vs_nb.png"
    fig.savefig(png, dpi=150)
    for b, m in zip(batches, means):
        print(f"N_B = {b:3d}: mean defects {m:.3f} %")
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
