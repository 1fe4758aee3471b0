#!/usr/bin/env python3
"""CalculiX .dat (*NODE PRINT tables) -> reference CSV on stdout.

Usage: python3 dat_to_csv.py job.dat > job.ref.csv

ccx writes one block per increment and request:
    ' total force (fx,fy,fz) for set TOP and time  0.5000000E-01'   (TOTALS=ONLY)
    ' forces (fx,fy,fz) for set TOP and time ...'                    (one row per node)
    ' displacements (vx,vy,vz) for set TIP and time ...'             (one row per node)
followed by a blank line and the rows ('label v1 v2 v3', or 'v1 v2 v3' for totals).
Output columns: time (total time), then per set RF1@SET,RF2@SET,RF3@SET (summed reaction
force) and U1@SET,U2@SET,U3@SET (mean displacement), as in seatlab's history.csv.
"""
import re
import sys

HEAD = re.compile(r"^\s*(total force|forces|displacements) \((\w+),(\w+),(\w+)\) for set (\S+) and time\s+(\S+)")


def parse(path):
    rows = {}  # time -> {column: value}
    columns = []
    lines = open(path).read().splitlines()
    i = 0
    while i < len(lines):
        m = HEAD.match(lines[i])
        i += 1
        if not m:
            continue
        kind, setname, time = m.group(1), m.group(5), float(m.group(6))
        vals = []
        while i < len(lines) and not lines[i].strip():
            i += 1
        while i < len(lines) and lines[i].strip() and not HEAD.match(lines[i]):
            f = lines[i].split()
            vals.append([float(x) for x in f[-3:]])
            i += 1
        var = "U" if kind == "displacements" else "RF"
        n = len(vals)
        agg = [sum(v[k] for v in vals) for k in range(3)]
        if var == "U":
            agg = [a / n for a in agg]
        row = rows.setdefault(time, {})
        for k in range(3):
            col = f"{var}{k + 1}@{setname}"
            if col not in columns:
                columns.append(col)
            row[col] = agg[k]
    return columns, rows


def main():
    columns, rows = parse(sys.argv[1])
    print(",".join(["time"] + columns))
    for t in sorted(rows):
        print(",".join([repr(t)] + [repr(rows[t].get(c, float("nan"))) for c in columns]))


if __name__ == "__main__":
    main()
