#!/usr/bin/env python3
"""Plots seatlab's histories against the committed ccx references (crosscheck.png).

    for d in foam_iso3386 cantilever_nh block_grav_p; do
        seatlab solve verification/ccx/$d.inp -o /tmp/xc/$d --pressure-stiffness full
    done
    python3 verification/ccx/plot_crosscheck.py /tmp/xc verification/ccx/crosscheck.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [("foam_iso3386", "RF3@TOP", -1, "ISO 3386-1 foam block: top force [N]"),
          ("cantilever_nh", "U3@TIP", -1, "Neo-Hookean cantilever: tip deflection [mm]"),
          ("block_grav_p", "RF3@BOT", 1, "gravity, then pressure: bottom reaction [N]")]


def table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


def main():
    runs, out = sys.argv[1], sys.argv[2]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, (deck, col, sign, title) in zip(axes, PANELS):
        ref = table(f"{sys.path[0]}/{deck}.ref.csv")
        ours = table(f"{runs}/{deck}/history.csv")
        ax.plot([float(r["time"]) for r in ref], [sign * float(r[col]) for r in ref], "o",
                mfc="none", label="CalculiX 2.20")
        ax.plot([float(r["time"]) for r in ours], [sign * float(r[col]) for r in ours], "-",
                label="seatlab")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("total time")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
