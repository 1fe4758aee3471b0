#!/usr/bin/env python3
"""Writes synthetic_4cycles.csv: a SYNTHETIC ISO 3386-1-style test (not a measurement).

    python3 crates/foam/tests/data/make_synthetic_test.py > crates/foam/tests/data/synthetic_4cycles.csv

Specimen 100 x 100 x 50 mm, four load/unload cycles to 70 % (35 mm), force in N and
displacement in mm, compression negative (as many machines export it). The average of
loading and unloading of cycles 3-4 is the HYPERFOAM N = 2 curve (nu = 0, closed form
P = sum 2 mu_i/alpha_i (1/l - l^(alpha_i - 1)), l = 1 - e) with mu = (12, 1.8) kPa,
alpha = (12, 2); loading is that curve x (1 + h), unloading x (1 - h), h = 0.25 (1 - e/0.7)^0.5,
so the loop closes at the peak. Cycle 1 is 10 % and cycle 2 4 % stiffer (conditioning),
and 1 % pseudo-random noise (fixed seed) is added to the force.
"""
import math
import random

MU, ALPHA = (12.0, 1.8), (12.0, 2.0)
AREA, H, PEAK, STEPS = 100.0 * 100.0, 50.0, 0.70, 70


def stress_kpa(e):
    l = 1.0 - e
    return sum(2 * m / a * (1 / l - l ** (a - 1)) for m, a in zip(MU, ALPHA))


def main():
    rnd = random.Random(3386)
    print("# SYNTHETIC test made by make_synthetic_test.py (see its docstring); not a measured foam")
    print("time [s], displacement [mm], force [N]")
    t = 0.0
    for cycle, stiff in enumerate((1.10, 1.04, 1.0, 1.0), start=1):
        path = [(i / STEPS * PEAK, +1) for i in range(STEPS + 1)]
        path += [((STEPS - i) / STEPS * PEAK, -1) for i in range(0, STEPS + 1)]
        for e, direction in path:
            h = 0.25 * math.sqrt(max(0.0, 1 - e / PEAK))
            s = stiff * stress_kpa(e) * (1 + direction * h) * (1 + 0.01 * rnd.gauss(0, 1))
            force = s * 1e-3 * AREA  # kPa -> N/mm2 (MPa) x mm2
            print(f"{t:.2f}, {-e * H:.4f}, {-force:.5f}")
            t += 0.5


if __name__ == "__main__":
    main()
