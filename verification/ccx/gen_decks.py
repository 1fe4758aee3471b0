#!/usr/bin/env python3
"""Writes the CalculiX cross-check decks of verification/ccx/ (run: python3 gen_decks.py).

Each deck is plain Abaqus/CalculiX input that both `ccx` and `seatlab solve` read.
The decks are committed; this script documents how they were made.

  foam_iso3386.inp   ISO 3386-1 compression: 100 x 100 x 50 mm block, HYPERFOAM N=2,
                     top pressed 35 mm by prescribed displacement, NLGEOM.
  cantilever_nh.inp  Neo-Hookean cantilever 100 x 10 x 10 mm under a tip load, NLGEOM.
  block_grav_p.inp   Two steps: gravity (step 1), then a follower pressure on the top
                     face ramped on (step 2); Neo-Hookean block, NLGEOM.
Units: mm, N, MPa, tonne/mm^3, s.
"""


def box(nx, ny, nz, lx, ly, lz):
    """Nodes (label -> xyz) and C3D8 connectivity of a structured box mesh."""
    nodes = {}
    lab = lambda i, j, k: 1 + i + (nx + 1) * (j + (ny + 1) * k)
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                nodes[lab(i, j, k)] = (lx * i / nx, ly * j / ny, lz * k / nz)
    elems = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                elems.append([lab(i, j, k), lab(i + 1, j, k), lab(i + 1, j + 1, k), lab(i, j + 1, k),
                              lab(i, j, k + 1), lab(i + 1, j, k + 1), lab(i + 1, j + 1, k + 1),
                              lab(i, j + 1, k + 1)])
    return nodes, elems, lab


def mesh_cards(nodes, elems):
    out = ["*NODE"]
    out += [f"{n}, {x:.6g}, {y:.6g}, {z:.6g}" for n, (x, y, z) in nodes.items()]
    out.append("*ELEMENT, TYPE=C3D8, ELSET=EALL")
    out += [f"{e + 1}, " + ", ".join(map(str, c)) for e, c in enumerate(elems)]
    return out


def nset(name, labels):
    labels = sorted(labels)
    out = [f"*NSET, NSET={name}"]
    out += [", ".join(map(str, labels[i:i + 16])) for i in range(0, len(labels), 16)]
    return out


def foam():
    nx, ny, nz = 4, 4, 2
    nodes, elems, lab = box(nx, ny, nz, 100.0, 100.0, 50.0)
    bot = [lab(i, j, 0) for i in range(nx + 1) for j in range(ny + 1)]
    top = [lab(i, j, nz) for i in range(nx + 1) for j in range(ny + 1)]
    return "\n".join([
        "*HEADING",
        "ISO 3386-1 foam compression: 100x100x50 mm block, HYPERFOAM N=2, top pressed 35 mm",
        *mesh_cards(nodes, elems),
        *nset("BOT", bot), *nset("TOP", top),
        *nset("FIXXY", [lab(0, 0, 0)]), *nset("FIXY", [lab(nx, 0, 0)]),
        "** PU seat-cushion foam (mm, N, MPa). Placeholder parameters chosen inside the ranges of",
        "** shared/reference/domain-facts.md 5.1-5.2 [U]: E0 = 2(mu1+mu2) = 25.6 kPa (20-80 kPa),",
        "** alpha1 = 8 (5-20), CV40 = 7.3 kPa (4-9 kPa); nu = 0 as in the thesis' fits; the",
        "** negative alpha2 gives densification (47 kPa at 70 %). Not a measured fit.",
        "*MATERIAL, NAME=PU",
        "*HYPERFOAM, N=2",
        "0.012, 8.0, 0.0008, -2.0, 0.0, 0.0",
        "*DENSITY",
        "5e-11",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=PU",
        "*STEP, NLGEOM, INC=200",
        "*STATIC",
        "0.05, 1.0, 1e-05, 0.05",
        "*BOUNDARY",
        "BOT, 3, 3, 0.0",
        "FIXXY, 1, 2, 0.0",
        "FIXY, 2, 2, 0.0",
        "TOP, 3, 3, -35.0",
        "*NODE PRINT, NSET=TOP, TOTALS=ONLY",
        "RF",
        "*NODE PRINT, NSET=BOT, TOTALS=ONLY",
        "RF",
        "*END STEP",
        ""])


def cantilever():
    nx, ny, nz = 20, 2, 2
    nodes, elems, lab = box(nx, ny, nz, 100.0, 10.0, 10.0)
    root = [lab(0, j, k) for j in range(ny + 1) for k in range(nz + 1)]
    tip = [lab(nx, j, k) for j in range(ny + 1) for k in range(nz + 1)]
    f = -0.5 / len(tip)
    return "\n".join([
        "*HEADING",
        "Neo-Hookean cantilever 100x10x10 mm, clamped root, 0.5 N tip load in -z, NLGEOM",
        *mesh_cards(nodes, elems),
        *nset("ROOT", root), *nset("TIP", tip),
        "** Rubber-like: C10 = 0.5 MPa (mu = 1 MPa), D1 = 0.2 /MPa (K = 10 MPa, nu = 0.45).",
        "*MATERIAL, NAME=RUBBER",
        "*HYPERELASTIC, NEO HOOKE",
        "0.5, 0.2",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=RUBBER",
        "*STEP, NLGEOM, INC=200",
        "*STATIC",
        "0.1, 1.0, 1e-05, 0.1",
        "*BOUNDARY",
        "ROOT, 1, 3, 0.0",
        "*CLOAD",
        *[f"{n}, 3, {f:.12g}" for n in tip],
        "*NODE PRINT, NSET=ROOT, TOTALS=ONLY",
        "RF",
        "*NODE PRINT, NSET=TIP",
        "U",
        "*END STEP",
        ""])


def block():
    nx, ny, nz = 3, 3, 6
    nodes, elems, lab = box(nx, ny, nz, 60.0, 60.0, 100.0)
    bot = [lab(i, j, 0) for i in range(nx + 1) for j in range(ny + 1)]
    top_faces = [f"{1 + i + nx * (j + ny * (nz - 1))}, P2, 0.005"
                 for j in range(ny) for i in range(nx)]
    return "\n".join([
        "*HEADING",
        "Soft Neo-Hookean block 60x60x100 mm: gravity (step 1), then top pressure 5 kPa (step 2)",
        *mesh_cards(nodes, elems),
        *nset("BOT", bot),
        *nset("FIXXY", [lab(0, 0, 0)]), *nset("FIXY", [lab(nx, 0, 0)]),
        "** Gravity acts on the upper five layers only (EUP): no load at the constrained bottom",
        "** nodes, where ccx's RF (internal force) and seatlab's/Abaqus' RF (reaction balancing",
        "** all loads) would differ by the load applied there.",
        "*ELSET, ELSET=EUP, GENERATE",
        f"{nx * ny + 1}, {nx * ny * nz}, 1",
        "** Soft tissue-like: mu = 20 kPa (C10 = 0.01 MPa), K = 0.2 MPa (D1 = 10 /MPa),",
        "** density 1000 kg/m^3 = 1e-9 t/mm^3; weight of EUP 60*60*(500/6)*1e-9*9810 = 2.943 N.",
        "*MATERIAL, NAME=TISSUE",
        "*HYPERELASTIC, NEO HOOKE",
        "0.01, 10.0",
        "*DENSITY",
        "1e-09",
        "*SOLID SECTION, ELSET=EALL, MATERIAL=TISSUE",
        "*STEP, NLGEOM, INC=200",
        "*STATIC",
        "0.1, 1.0, 1e-05, 0.1",
        "*BOUNDARY",
        "BOT, 3, 3, 0.0",
        "FIXXY, 1, 2, 0.0",
        "FIXY, 2, 2, 0.0",
        "*DLOAD",
        "EUP, GRAV, 9810.0, 0.0, 0.0, -1.0",
        "*NODE PRINT, NSET=BOT, TOTALS=ONLY",
        "RF",
        "*END STEP",
        "*STEP, NLGEOM, INC=200",
        "*STATIC",
        "0.1, 1.0, 1e-05, 0.1",
        "*DLOAD",
        *top_faces,
        "*NODE PRINT, NSET=BOT, TOTALS=ONLY",
        "RF",
        "*END STEP",
        ""])


if __name__ == "__main__":
    for name, text in [("foam_iso3386", foam()), ("cantilever_nh", cantilever()),
                       ("block_grav_p", block())]:
        with open(f"{name}.inp", "w") as f:
            f.write(text)
