"""Figure of the CalculiX cross-check: uniaxial nominal stress of the three one-element decks,
ccx 2.20 increments (markers) against `seatlab material` curves (lines).

    cargo build --release -p seatlab
    python3 crates/materials/tests/ccx/plot.py target/release/seatlab
writes crates/materials/tests/ccx/uniaxial.png (needs matplotlib).
"""
import csv
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
exe = sys.argv[1] if len(sys.argv) > 1 else "seatlab"
decks = [("foam_uniaxial", "hyperfoam N=2, nu = 0.1, 0.3"),
         ("ogden_uniaxial", "Ogden N=3 (Treloar), D1..D3"),
         ("neohooke_uniaxial", "Neo-Hooke C10 = 0.5, D1 = 0.1")]
fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, (deck, title) in zip(axes, decks):
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([exe, "material", os.path.join(here, deck + ".inp"), "-o", out,
                        "--points", "381"], check=True, capture_output=True)
        rows = list(csv.DictReader(open(os.path.join(out, "MAT.csv"))))
    ref = list(csv.DictReader(open(os.path.join(here, deck + ".csv"))))
    e_ref = [float(r["u3"]) for r in ref]
    lo, hi = min(e_ref + [0.0]), max(e_ref + [0.0])
    sel = [r for r in rows if lo - 0.02 <= float(r["nominal_strain"]) <= hi + 0.02]
    ax.plot([float(r["nominal_strain"]) for r in sel], [float(r["uniaxial"]) for r in sel],
            "-", label="seatlab (homogeneous solution)")
    ax.plot(e_ref, [float(r["rf3"]) for r in ref], "o", ms=3, mfc="none",
            label="CalculiX 2.20, one C3D8")
    ax.set_title(title)
    ax.set_xlabel("nominal strain")
    ax.set_ylabel("nominal stress [MPa]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(here, "uniaxial.png"), dpi=110)
print("wrote", os.path.join(here, "uniaxial.png"))
