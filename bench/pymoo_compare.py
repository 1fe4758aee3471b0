#!/usr/bin/env python3
"""Optimiser benchmark: seatlab's MOGA-II and NSGA-II next to pymoo's NSGA-II.

For each problem (ZDT1-3 with 30 variables, DTLZ2 with 3 objectives and 12 variables,
BNH, TNK, OSY) and each of 10 seeds, runs 100 generations x 100 designs (10,000
evaluations) of

  * seatlab MOGA-II and NSGA-II: `seatlab study bench --problem P --algorithm A --seeds N --json`
  * pymoo NSGA-II (defaults: SBX eta 15 p 0.9, PM eta 20, random initial population,
    duplicate elimination), seeds 0..N-1,

and scores the final feasible non-dominated set of every run with pymoo's own HV and IGD
indicators: HV on objectives normalised by the ideal/nadir of the true front (taken from
seatlab's report, which also gives the front sample), reference point 1.1 per objective;
IGD in objective units against the same front sample. seatlab's own HV/IGD figures are
printed beside pymoo's computation of them as a cross-check.

Usage:  python3 bench/pymoo_compare.py [--seatlab PATH] [--seeds 10] [--problems zdt1,...]
        [--markdown bench/optimizers.md]
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

try:
    import numpy as np
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.indicators.hv import HV
    from pymoo.indicators.igd import IGD
    from pymoo.optimize import minimize
    from pymoo.problems import get_problem
except ImportError:
    subprocess.check_call([sys.executable, "-m", "pip", "install", "pymoo", "scikit-learn"])
    import numpy as np
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.indicators.hv import HV
    from pymoo.indicators.igd import IGD
    from pymoo.optimize import minimize
    from pymoo.problems import get_problem

PROBLEMS = {
    "zdt1": lambda: get_problem("zdt1", n_var=30),
    "zdt2": lambda: get_problem("zdt2", n_var=30),
    "zdt3": lambda: get_problem("zdt3", n_var=30),
    "dtlz2": lambda: get_problem("dtlz2", n_var=12, n_obj=3),
    "bnh": lambda: get_problem("bnh"),
    "tnk": lambda: get_problem("tnk"),
    "osy": lambda: get_problem("osy"),
}


def seatlab_report(exe, problem, algorithm, seeds):
    out = subprocess.run(
        exe + ["study", "bench", "--problem", problem, "--algorithm", algorithm, "--seeds", str(seeds), "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    return json.loads(out)


def scorer(report):
    norm = report["normalisation"]
    ideal, nadir = np.array(norm["ideal"]), np.array(norm["nadir"])
    hv = HV(ref_point=np.array(norm["reference_point"]))
    igd = IGD(np.array(report["reference_front"]))

    def score(front):
        if front is None or len(front) == 0:
            return 0.0, float("inf")
        f = np.atleast_2d(np.array(front, dtype=float))
        return float(hv((f - ideal) / (nadir - ideal))), float(igd(f))

    return score


def pymoo_runs(problem, seeds, score):
    rows = []
    for seed in range(seeds):
        prob = PROBLEMS[problem]()
        t = time.perf_counter()
        res = minimize(prob, NSGA2(pop_size=100), ("n_gen", 100), seed=seed, verbose=False)
        dt = time.perf_counter() - t
        front = res.F
        if front is not None and res.G is not None and prob.n_ieq_constr > 0:
            feasible = np.all(np.atleast_2d(res.G) <= 0, axis=1)
            front = np.atleast_2d(front)[feasible]
        hv, igd = score(front)
        rows.append((hv, igd, dt))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seatlab", default="target/release/seatlab")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--problems", default=",".join(PROBLEMS))
    ap.add_argument("--markdown", default=None)
    a = ap.parse_args()
    exe = a.seatlab.split()
    lines = [
        "| problem | algorithm | median HV | min HV | max HV | median IGD | median time/run (s) | HV by seatlab |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    verdicts = []
    for p in a.problems.split(","):
        reports = {alg: seatlab_report(exe, p, alg, a.seeds) for alg in ("moga2", "nsga2")}
        score = scorer(reports["moga2"])
        results = {}
        for alg, rep in reports.items():
            rows = [score(s["front"]) + (s["seconds"],) for s in rep["seeds"]]
            results["seatlab " + alg] = (rows, rep["median"]["hypervolume"])
        results["pymoo nsga2"] = (pymoo_runs(p, a.seeds, score), float("nan"))
        for name, (rows, own_hv) in results.items():
            hvs = [r[0] for r in rows]
            lines.append(
                f"| {p} | {name} | {statistics.median(hvs):.4f} | {min(hvs):.4f} | {max(hvs):.4f} | "
                f"{statistics.median([r[1] for r in rows]):.4g} | {statistics.median([r[2] for r in rows]):.3f} | "
                f"{'' if own_hv != own_hv else f'{own_hv:.4f}'} |"
            )
        ref = statistics.median([r[0] for r in results["pymoo nsga2"][0]])
        for name in ("seatlab moga2", "seatlab nsga2"):
            mine = statistics.median([r[0] for r in results[name][0]])
            verdicts.append(f"{p}: {name} median HV {mine:.4f} vs pymoo {ref:.4f} ({100 * (mine - ref) / ref:+.2f} %)")
        print(lines[-3], lines[-2], lines[-1], sep="\n", flush=True)
    text = "\n".join(lines) + "\n\n" + "\n".join(verdicts) + "\n"
    print()
    print(text)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
