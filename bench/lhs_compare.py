#!/usr/bin/env python3
"""Latin hypercube quality at 100 runs x 9 variables: scipy's LatinHypercube with its
discrepancy optimisation ("random-cd") and Lloyd-free defaults, five seeds; prints the
centred L2 discrepancy (scipy.stats.qmc.discrepancy, method "CD") and the largest
absolute column correlation. Compare with
`cargo run --release -p seatlab-study --example lhs_quality`.
"""
import numpy as np
from scipy.stats import qmc

for opt in (None, "random-cd"):
    for seed in range(5):
        x = qmc.LatinHypercube(d=9, optimization=opt, seed=seed).random(100)
        c = np.corrcoef(x.T)
        np.fill_diagonal(c, 0)
        print(f"scipy optimization={opt} seed {seed}: CD2 {np.sqrt(qmc.discrepancy(x, method='CD')):.5f}  max|r| {np.abs(c).max():.4f}")
