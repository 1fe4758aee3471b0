#!/usr/bin/env python3
"""Writes the pressure-mat export fixtures of seatlab-comfort's reader tests.

Each file follows a documented vendor layout (shared/reference/domain-facts.md §3.3) with the
mess real exports carry: byte-order mark, CRLF, decimal commas in quoted fields, blank separator
lines, upper/mixed-case labels with and without colons, blanked sensels, two sensors per frame,
end markers. The per-frame header totals (as the vendor writes them, rounded) and the exact
totals (in expected.json) are computed here in plain Python, independently of the Rust code.

Regenerate:  python3 crates/comfort/tests/data/make_fixtures.py   (deterministic, seed 5)
"""
import json, math, os, random

HERE = os.path.dirname(os.path.abspath(__file__))
rng = random.Random(5)
MMHG_N_PER_CM2 = 13595.1 * 9.80665 * 1e-3 / 1e4  # 1 mmHg in N/cm2
PSI_KPA = 0.45359237 * 9.80665 / 0.0254**2 / 1e3

def field(rows, cols, kind, scale):
    """A seat-like (two peaks + thighs) or back-like map in N/cm2, with noise and a threshold."""
    m = []
    for r in range(rows):
        row = []
        for c in range(cols):
            x, y = c - cols / 2 + 0.5, r
            if kind == "seat":
                p = 2.2 * (math.exp(-((x - 4.5) ** 2 + (y - 9) ** 2) / 6) + math.exp(-((x + 4.5) ** 2 + (y - 9) ** 2) / 6))
                p += 0.35 if 15 <= y <= 30 and 1.5 <= abs(x) <= 11 else 0.0
            else:
                p = 0.3 if 3 <= y <= 14 and abs(x) <= 12 else 0.0
                p += 0.5 * math.exp(-((abs(x) - 6) ** 2 + (y - 28) ** 2) / 10)
            p = scale * p * (1 + 0.05 * (rng.random() - 0.5))
            row.append(round(p, 2) if p >= 0.07 else 0.0)  # threshold 0.07 N/cm2, 2 decimals
        m.append(row)
    return m

def totals(m, sensel_cm2, to_ncm2=1.0):
    """Vendor totals: mean/peak/min of loaded cells (file unit), area cm2, load N, COP 1-based."""
    cells = [(r, c, v) for r, row in enumerate(m) for c, v in enumerate(row) if v is not None and v > 0]
    s = sum(v for _, _, v in cells)
    return {
        "mean": s / len(cells), "peak": max(v for *_, v in cells), "min": min(v for *_, v in cells),
        "area_cm2": len(cells) * sensel_cm2, "load_n": s * to_ncm2 * sensel_cm2,
        "cop_row": sum((r + 1) * v for r, _, v in cells) / s, "cop_col": sum((c + 1) * v for _, c, v in cells) / s,
    }

def fmt_comma(v):
    return f'"{v:.2f}"'.replace(".", ",")

expected = {}

# 1. XSENSOR text export: BOM, CRLF, 2 frames x 2 sensors (seat, back), mixed-case labels,
#    some without colons, blank lines, END marker.  Units N/cm2, 1.27 cm sensels.
lines, exp = ["\ufeffFile: subject03.xsn", "Units: N/cm2", "Threshold: 0.07", ""], []
for frame in (1, 2):
    lines += ["", f"Frame: {frame}", 'Date: "2016-08-09"', f'Time: "10:07:{15 + frame}.110"', ""]
    fe = []
    for si, (kind, sid) in enumerate((("seat", "S0240"), ("back", "S0241"))):
        m = field(36, 36, kind, 1.0 + 0.1 * frame)
        t = totals(m, 1.27 * 1.27)
        fe.append(t)
        lab = (lambda s: s.upper()) if si == 1 else (lambda s: s)
        lines += [f'{lab("Sensor")}: "LX100:36.36.02 {sid}"', f"{lab('Rows')}: 36", f"{lab('Columns')} 36",
                  f"COP Row: {t['cop_row']:.2f}", f"cop column: {t['cop_col']:.2f}",
                  "Sensel Width (cm): 1.27", "Sensel Height (cm): 1.27",
                  f"Average Pressure (N/cm2): {t['mean']:.2f}", f"Peak Pressure (N/cm2): {t['peak']:.2f}",
                  f"Minimum Pressure (N/cm2): {t['min']:.2f}", f"Contact Area (cm^2): {t['area_cm2']:.2f}",
                  f"Est. Load (N): {t['load_n']:.2f}", "Std Dev (N/cm2): 0.41", "Sensels:"]
        lines += [" ".join(f"{v:.2f}" if v else "0.0" for v in row) for row in m]
        lines.append("")
    exp.append(fe)
lines += ["END", ""]
open(os.path.join(HERE, "xsensor_two_sensors.txt"), "w", newline="").write("\r\n".join(lines))
expected["xsensor_two_sensors.txt"] = {"unit": "N/cm2", "kpa_per_unit": 10.0, "frames": exp}

# 2. XSENSOR CSV variant: quoted decimal commas, blanked sensels (empty fields), Units mmHg,
#    labels as first CSV cell, lower-case keys, one frame, one sensor of 12 x 10 at 1.27 cm.
m = [[round(v / MMHG_N_PER_CM2, 2) for v in row] for row in field(12, 10, "seat", 1.0)]
for r, c in ((0, 0), (0, 9), (11, 0), (11, 9), (5, 0)):
    m[r][c] = None  # masked corner sensels
t = totals(m, 1.27 * 1.27, MMHG_N_PER_CM2)
lines = ["\ufeff\"File\",\"demo,seat.xsn\"", "units,mmHg", "", "FRAME,1", '"Sensor","PX100:36.36.02 S1234"', "rows,12",
         "COLUMNS,10", f"COP Row,{fmt_comma(t['cop_row'])}", f"COP Column,{fmt_comma(t['cop_col'])}",
         'Sensel Width (cm),"1,27"', 'Sensel Height (cm),"1,27"',
         f"Average Pressure (mmHg),{fmt_comma(t['mean'])}", f"Peak Pressure (mmHg),{fmt_comma(t['peak'])}",
         f"Contact Area (cm^2),{fmt_comma(t['area_cm2'])}", f"Est. Load (N),{fmt_comma(t['load_n'])}", "Sensels"]
lines += [",".join("" if v is None else fmt_comma(v) if v else "0" for v in row) for row in m]
lines += ["", "", "*** End of File ***"]
open(os.path.join(HERE, "xsensor_decimal_comma.csv"), "w", newline="").write("\r\n".join(lines) + "\r\n")
expected["xsensor_decimal_comma.csv"] = {"unit": "mmHg", "kpa_per_unit": MMHG_N_PER_CM2 * 10, "frames": [[t]]}

# 3. Tekscan ASCII (.asf): KEY value header ending with ASCII_DATA @@, 3 frames in psi,
#    row spacing in cm, a trailing @@ end marker; 8 x 6 sensels of 1.47 cm.
frames = []
for k in range(3):
    frames.append([[round(v * 10 / PSI_KPA, 3) for v in row] for row in field(8, 6, "seat", 0.6 + 0.2 * k)])
hdr = ["DATA_TYPE MOVIE", "VERSION 7.00-0", "SENSOR_TYPE 5330", "ROWS 8", "COLS 6", "ROW_SPACING 1.47 cm",
       "COL_SPACING 1.47 cm", "SENSEL_AREA 2.1609 cm2", "NOISE_THRESHOLD 1", "SECONDS_PER_FRAME 0.01",
       "UNITS PSI", "START_FRAME 1", "END_FRAME 3", "ASCII_DATA @@", ""]
body = []
for k, fm in enumerate(frames):
    body += [f"Frame {k + 1}"] + [",".join(f"{v:g}" for v in row) for row in fm] + [""]
open(os.path.join(HERE, "tekscan.asf"), "w", newline="").write("\n".join(hdr + body + ["@@", ""]))
expected["tekscan.asf"] = {"unit": "psi", "kpa_per_unit": PSI_KPA,
                           "frames": [[totals(fm, 1.47 * 1.47, PSI_KPA / 10)] for fm in frames]}

# 4. Plain matrix, semicolons and decimal commas, g/cm2, two frames separated by blank lines.
fr = [[[round(v * 10 / 0.0980665, 1) for v in row] for row in field(14, 12, "seat", s)] for s in (1.0, 1.2)]
txt = "\n\n".join("\n".join(";".join(f"{v:.1f}".replace(".", ",") for v in row) for row in f) for f in fr) + "\n"
open(os.path.join(HERE, "matrix_semicolon.csv"), "w").write("# exported map, g/cm2\n" + txt)
expected["matrix_semicolon.csv"] = {"unit": "g/cm2", "kpa_per_unit": 0.0980665,
                                    "frames": [[totals(f, 1.27 * 1.27, 0.0980665 / 10)] for f in fr]}

json.dump(expected, open(os.path.join(HERE, "expected.json"), "w"), indent=1)
print("wrote", ", ".join(sorted(expected)))
