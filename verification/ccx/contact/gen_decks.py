#!/usr/bin/env python3
"""Writes the contact cross-check decks of verification/ccx/contact/ (python3 gen_decks.py 33.1).

Both decks are plain CalculiX 2.20 input that `seatlab solve` reads unchanged: the rigid
body is a layer of ordinary C3D8 elements with `*RIGID BODY, ELSET=, REF NODE=, ROT NODE=`
(ccx knows no R3D4), the penalty is `PRESSURE-OVERCLOSURE=LINEAR` with the same slope K in
both codes and `*FRICTION` gives mu and the same stick slope. Units mm, N, MPa.

  iso_plate.inp  ISO 3386-1: a quarter (symmetry planes x = 0, y = 0) of the 100 x 100 x 50 mm
                 block, library foam ID07 (HYPERFOAM N=2), rigid C3D8 plate, friction 0.8;
                 step 1 presses 35 mm (70 %), step 2 returns to 0. K = 1 MPa/mm: at the
                 peak pressure (10.7 kPa at 70 %) the penetration is 0.011 mm = 0.03 % of the
                 stroke. Stick slope 0.1 MPa/mm.
  indenter.inp   A rigid buttock-shaped form (two ischial spheres R = 45 mm, 110 mm apart,
                 blended into an ellipsoid 440 x 400 x 80 mm) pressed into a 400 x 400 x 80 mm
                 cushion of ID12 (the hardest library foam) on a fixed base, friction 0.2; a quarter model (both
                 symmetry planes). Displacement control of the form's reference node to the
                 depth at which the full model carries 500 N (see README.md for why).
                 K = 0.1 MPa/mm (a point-like first touch chatters in ccx with K = 1): at the
                 peak pressure (about 16 kPa) the penetration is 0.16 mm = 0.5 % of the
                 depth. Stick slope 0.01 MPa/mm.
"""
import math
import sys

ID12 = [
    "** library foam ID12 (seatlab foam show ID12): DERIVED card, CV40 9.0 kPa, N=2, nu=0",
    "*MATERIAL, NAME=ID07",
    "*HYPERFOAM, N=2",
    "2.30762183e-2, 1.00000000e1, 1.26978588e-3, 2.00000000e0, 0.0, 0.0",
]
# Labels of the ISO plate deck's reference/rotation nodes (the indenter's follow its mesh).
REF = 9001

FOAM = [
    "** library foam ID07 (seatlab foam show ID07): DERIVED card, CV40 5.03 kPa, N=2, nu=0",
    "*MATERIAL, NAME=ID07",
    "*HYPERFOAM, N=2",
    "1.28913935e-2, 1.00000000e1, 7.09358406e-4, 2.00000000e0, 0.0, 0.0",
    "*MATERIAL, NAME=RIGID",
    "*ELASTIC",
    "1000.0, 0.3",
]


def lines(labels, per=16):
    labels = sorted(labels)
    return [", ".join(map(str, labels[i:i + per])) for i in range(0, len(labels), per)]


def nset(name, labels):
    return [f"*NSET, NSET={name}", *lines(labels)]


def block(xs, ys, zs, first_node=1, first_elem=1):
    """Structured C3D8 block on the grid xs x ys x zs(i, j, k) (callable or list)."""
    nx, ny, nz = len(xs) - 1, len(ys) - 1, (len(zs) - 1 if isinstance(zs, list) else 1)
    lab = lambda i, j, k: first_node + i + (nx + 1) * (j + (ny + 1) * k)
    nodes = {}
    for k in range(nz + 1):
        for j in range(ny + 1):
            for i in range(nx + 1):
                z = zs[k] if isinstance(zs, list) else zs(xs[i], ys[j], k)
                nodes[lab(i, j, k)] = (xs[i], ys[j], z)
    elems = {}
    e = first_elem
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                elems[e] = [lab(i, j, k), lab(i + 1, j, k), lab(i + 1, j + 1, k), lab(i, j + 1, k),
                            lab(i, j, k + 1), lab(i + 1, j, k + 1), lab(i + 1, j + 1, k + 1),
                            lab(i, j + 1, k + 1)]
                e += 1
    return nodes, elems, lab


def grid(a, b, n):
    return [a + (b - a) * i / n for i in range(n + 1)]


def mesh(nodes, elems, elset):
    out = ["*NODE"] + [f"{n}, {x:.9g}, {y:.9g}, {z:.9g}" for n, (x, y, z) in nodes.items()]
    out.append(f"*ELEMENT, TYPE=C3D8, ELSET={elset}")
    out += [f"{e}, " + ", ".join(map(str, c)) for e, c in elems.items()]
    return out


def contact(mu, k, stick, kind="SURFACE TO SURFACE"):
    return [
        "*SURFACE INTERACTION, NAME=SI",
        "*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR",
        f"{k}",
        "*FRICTION",
        f"{mu}, {stick}",
        f"*CONTACT PAIR, INTERACTION=SI, TYPE={kind}",
        "FOAMTOP, RIGIDBOT",
    ]


def cushion(lx, ly, h, nx, ny, nz):
    """Foam block [0,lx]x[0,ly]x[0,h]: nodes, elements, lab, face sets."""
    nodes, elems, lab = block(grid(0, lx, nx), grid(0, ly, ny), grid(0, h, nz))
    top_elems = [1 + i + nx * (j + ny * (nz - 1)) for j in range(ny) for i in range(nx)]
    sets = {
        "BOT": [lab(i, j, 0) for i in range(nx + 1) for j in range(ny + 1)],
        "XSYM": [lab(0, j, k) for j in range(ny + 1) for k in range(nz + 1)],
        "YSYM": [lab(i, 0, k) for i in range(nx + 1) for k in range(nz + 1)],
    }
    return nodes, elems, top_elems, sets


def rigid(xs, ys, bottom, top, first_node, first_elem):
    """One layer of C3D8 between z = bottom(x, y) and z = top: the rigid form."""
    zs = lambda x, y, k: bottom(x, y) if k == 0 else top
    nodes, elems, _ = block(xs, ys, zs, first_node, first_elem)
    return nodes, elems


def deck(title, cush, form, ref_xyz, steps, extra_bc, foam=FOAM, ref=REF):
    (fn, fe, top_elems, sets), (rn, re_) = cush, form
    out = ["*HEADING", title]
    out += mesh(fn, fe, "FOAM")
    out += mesh(rn, re_, "FORM")
    out += ["*NODE", f"{ref}, {ref_xyz[0]}, {ref_xyz[1]}, {ref_xyz[2]}",
            f"{ref + 1}, {ref_xyz[0]}, {ref_xyz[1]}, {ref_xyz[2]}"]
    for name, labels in sets.items():
        out += nset(name, labels)
    out += nset("RP", [ref]) + nset("ROT", [ref + 1])
    out += ["*SURFACE, NAME=FOAMTOP, TYPE=ELEMENT"] + [f"{e}, S2" for e in top_elems]
    out += ["*SURFACE, NAME=RIGIDBOT, TYPE=ELEMENT"] + [f"{e}, S1" for e in re_]
    out += foam
    out += ["*SOLID SECTION, ELSET=FOAM, MATERIAL=ID07", "*SOLID SECTION, ELSET=FORM, MATERIAL=RIGID"]
    out += [f"*RIGID BODY, ELSET=FORM, REF NODE={ref}, ROT NODE={ref + 1}"]
    out += extra_bc
    out += ["*BOUNDARY", "BOT, 3, 3, 0.0", "XSYM, 1, 1, 0.0", "YSYM, 2, 2, 0.0",
            f"{ref}, 1, 2, 0.0", f"{ref + 1}, 1, 3, 0.0"]
    for s in steps:
        out += s
    return "\n".join(out) + "\n"


def step(inc, u3, outputs, ref=REF):
    return ["*STEP, NLGEOM, INC=1000", "*STATIC", inc, "*BOUNDARY", f"{ref}, 3, 3, {u3}",
            *outputs, "*END STEP"]


OUT = ["*NODE PRINT, NSET=RP", "U, RF", "*NODE PRINT, NSET=BOT, TOTALS=ONLY", "RF"]


def iso_plate():
    cush = cushion(50.0, 50.0, 50.0, 5, 5, 5)
    form = rigid([0.0, 60.0], [0.0, 60.0], lambda x, y: 50.0, 55.0, 1001, 1001)
    c = contact(0.8, 1.0, 0.1)
    steps = [step("0.02, 1.0, 1e-05, 0.05", -35.0, OUT), step("0.02, 1.0, 1e-05, 0.05", 0.0, OUT)]
    return deck("ISO 3386-1 quarter block 50x50x50 (of 100x100x50), ID07, rigid C3D8 plate, mu 0.8",
                cush, form, (0.0, 0.0, 55.0), steps, c)


def legacy_bottom(z0):
    """Height of the form's lower surface: ellipsoid (a, b, c) = (220, 200, 40) mm with
    lowest point z0, united smoothly (soft-min, k = 3 mm) with an ischial sphere R = 45 mm
    at (55, 0) whose lowest point is 12 mm below the ellipsoid's."""
    a, b, c, r, xs, drop, k = 220.0, 200.0, 40.0, 45.0, 55.0, 12.0, 3.0

    def f(x, y):
        s = min((x / a) ** 2 + (y / b) ** 2, 0.95)
        ze = z0 + c * (1.0 - math.sqrt(1.0 - s))
        d2 = (x - xs) ** 2 + y ** 2
        zs = (z0 - drop + r) - math.sqrt(r * r - d2) if d2 < r * r else z0 + 1e3
        m = min(ze, zs)
        return m - k * math.log(math.exp(-(ze - m) / k) + math.exp(-(zs - m) / k))
    return f


def indenter(depth, n=16, nz=4):
    """The committed CI deck indenter.inp (depth 33.1): uniform n x n x nz cushion, form of
    legacy_bottom on 10 mm facets, node-to-surface contact (session 3; with surface-to-surface
    ccx turned irregular beyond t = 0.915 and its peak disagreed: README.md). Labels: form 5001, reference node 9001 for n <= 16,
    else just above the cushion's (ccx sizes its arrays by the largest node label)."""
    cush = cushion(200.0, 200.0, 80.0, n, n, nz)
    z0 = 80.0 + 12.0  # the sphere's lowest point touches the cushion
    f = legacy_bottom(z0)
    # The form covers the whole quarter cushion and more, so that no form edge touches it.
    first = 5001 if n <= 16 else 1000 * math.ceil((len(cush[0]) + 1) / 1000) + 1
    form = rigid(grid(0.0, 230.0, 23), grid(0.0, 230.0, 23), f, 230.0, first, first)
    ref = 9001 if n <= 16 else 1000 * math.ceil((first + len(form[0])) / 1000) + 1
    # Node-to-surface in both codes: ccx's face-to-face contact on this deck is not a
    # consistent penalty solution and extrapolates its nodal CPRESS (README.md, session 3).
    c = contact(0.2, 0.1, 0.01, "NODE TO SURFACE")
    steps = [step("0.02, 1.0, 1e-05, 0.05", -depth, OUT, ref)]
    return deck(f"buttock indenter quarter model: 200x200x80 (of 400x400x80) ID12 cushion, mu 0.2, depth {depth}",
                cush, form, (0.0, 0.0, z0), steps, c, foam=ID12 + FOAM[4:], ref=ref)


def graded(x0, x1, lo, hi, h_fine, h_max, ratio=1.25):
    """Grid on [x0, x1]: uniform spacing h_fine on [lo, hi] (hi - lo a multiple of it), cells
    growing by `ratio` up to h_max away from it on both sides (the last cells of each side
    stretched to end on x0 and x1)."""
    def side(a, b):  # from a (fine end) towards b: the whole number of growing cells
        d, lengths, h = abs(b - a), [0.0], h_fine  # whose total is nearest |b - a|, scaled
        while lengths[-1] < d:
            h = min(h * ratio, h_max)
            lengths.append(lengths[-1] + h)
        if len(lengths) > 2 and lengths[-1] - d > d - lengths[-2]:
            lengths.pop()
        return [a + (b - a) * s / lengths[-1] for s in lengths]
    n = round((hi - lo) / h_fine)
    mid = [lo + (hi - lo) * i / n for i in range(n + 1)]
    left = side(lo, x0)[::-1] if lo > x0 else [lo]
    right = side(hi, x1) if hi < x1 else [hi]
    return left[:-1] + mid + right[1:]


# The buttock form: an ellipsoid (semi-axes A, B, C mm) with an ischial sphere R_SPH at
# (X_SPH, 0) whose lowest point is DROP below the ellipsoid's, united by a soft minimum of
# width K_BLEND; the ellipsoid is continued beyond s = S1 with its tangent in s (C1), so the
# form has no rim or kink anywhere. Full model: 330 x 310 mm ellipsoid, spheres 110 mm apart.
# K_BLEND = 8 mm rounds the concave crease between sphere and ellipsoid to a radius of about
# 30 mm (3 mm gave about 12 mm, and ccx's nodal CPRESS spiked there on 10 mm cushion cells).
# The sphere is exact for d <= D_CONE (distance from its axis) and continued beyond by its
# tangent cone (C1): the sphere alone ends at d = R with a vertical tangent, and with K_BLEND
# = 8 its soft-min term is still 0.7 mm at the rim, so cutting it there (session 3) left a
# step with a 37.6 deg crease between adjacent 2.5 mm facets (README.md). D_CONE = 42 mm lies
# beyond the sphere's crossing with the ellipsoid (d = 34 ... 38 mm) in every direction.
A, B, C, S1 = 165.0, 155.0, 55.0, 0.9
R_SPH, X_SPH, DROP, K_BLEND, D_CONE = 45.0, 55.0, 12.0, 8.0, 42.0


def indenter_bottom(z0):
    """Height of the form's lower surface (lowest point of the ellipsoid z0), smooth (C1):
    z = m - k ln(exp(-(z_e - m)/k) + exp(-(z_s - m)/k)), m = min(z_e, z_s), k = K_BLEND."""
    def ellipsoid(s):
        if s <= S1:
            return C * (1.0 - math.sqrt(1.0 - s))
        return C * ((1.0 - math.sqrt(1.0 - S1)) + (s - S1) / (2.0 * math.sqrt(1.0 - S1)))

    def sphere(d):  # height above the sphere's lowest point at distance d from its axis
        if d <= D_CONE:
            return R_SPH - math.sqrt(R_SPH ** 2 - d * d)
        root = math.sqrt(R_SPH ** 2 - D_CONE ** 2)
        return R_SPH - root + D_CONE / root * (d - D_CONE)

    def f(x, y):
        ze = z0 + ellipsoid((x / A) ** 2 + (y / B) ** 2)
        zs = z0 - DROP + sphere(math.hypot(x - X_SPH, y))
        m = min(ze, zs)
        return m - K_BLEND * math.log(math.exp(-(ze - m) / K_BLEND) + math.exp(-(zs - m) / K_BLEND))
    return f


def indenter_c1(depth, k=4, uniform=None, kind="SURFACE TO SURFACE"):
    """Quarter cushion 200 x 200 x 80 graded around the ischial sphere: 40 / k mm cells on
    x in [15, 95], y in [0, 40] (the sphere's contact patch; a node at its lowest point
    (55, 0)), growing by 1.25 to at most 12.5 mm elsewhere; nz = max(4, ceil(3k/4)) layers,
    each 1.15 times thinner than the one below.
    The form: 2.5 mm facets over the sphere (x in [5, 105], y in [0, 50]), up to 10 mm
    elsewhere, covering [0, 215]^2 (no form edge over the cushion). uniform = (N, NZ): a
    uniform N x N x NZ cushion instead (benchmark sizes); kind: the contact pair's TYPE."""
    h = 40.0 / k
    xs = graded(0.0, 200.0, 15.0, 95.0, h, 12.5)
    ys = graded(0.0, 200.0, 0.0, 40.0, h, 12.5)
    nz = max(4, math.ceil(3 * k / 4))
    t = [1.15 ** j for j in range(nz)][::-1]  # layer thicknesses, bottom to top, ratio 1.15
    zs = [80.0 * sum(t[:j]) / sum(t) for j in range(nz + 1)]
    if uniform:
        xs, ys, zs = grid(0.0, 200.0, uniform[0]), grid(0.0, 200.0, uniform[0]), grid(0.0, 80.0, uniform[1])
    nodes, elems, lab = block(xs, ys, zs)
    nx, ny, nzz = len(xs) - 1, len(ys) - 1, len(zs) - 1
    top_elems = [1 + i + nx * (j + ny * (nzz - 1)) for j in range(ny) for i in range(nx)]
    sets = {
        "BOT": [lab(i, j, 0) for i in range(nx + 1) for j in range(ny + 1)],
        "XSYM": [lab(0, j, kk) for j in range(ny + 1) for kk in range(nzz + 1)],
        "YSYM": [lab(i, 0, kk) for i in range(nx + 1) for kk in range(nzz + 1)],
    }
    # Compact labels: ccx 2.20 sizes its arrays by the largest node label (labels of 1e7
    # took > 16 GB on the 16 x 16 x 4 deck; killed by the kernel's OOM killer).
    form_label = 1000 * math.ceil((max(len(nodes), len(elems)) + 1) / 1000) + 1
    # The form's lowest point (under the sphere, lowered a little by the blend) touches the
    # cushion top z = 80 at t = 0.
    low = min(indenter_bottom(0.0)(X_SPH + 0.1 * i, 0.0) for i in range(-100, 101))
    z0 = 80.0 - low
    f = indenter_bottom(z0)
    fx = graded(0.0, 215.0, 5.0, 105.0, 2.5, 10.0)
    fy = graded(0.0, 215.0, 0.0, 50.0, 2.5, 10.0)
    form = rigid(fx, fy, f, z0 + 300.0, form_label, form_label)
    ref = 1000 * math.ceil((form_label + len(form[0])) / 1000) + 1
    # K = 0.1 MPa/mm, stick slope 0.01 (as the CI deck); K = 0.02 was tried: ccx's force
    # then fell 10 % below seatlab's (README.md).
    c = contact(0.2, 0.1, 0.01, kind)
    steps = lambda ref: [step("0.02, 1.0, 1e-05, 0.05", -depth, OUT, ref)]
    return deck(f"buttock indenter quarter model: 200x200x80 (of 400x400x80) ID12 cushion, k {k}, mu 0.2, depth {depth}",
                (nodes, elems, top_elems, sets), form, (0.0, 0.0, z0), steps(ref), c, foam=ID12 + FOAM[4:],
                ref=ref)


def facet_angle(path):
    """Largest angle (deg) between the normals of two FORM lower faces (S1) sharing an edge,
    read from a written deck, and that edge's midpoint: the smoothness check of the C1 form
    (README.md). Face normal: cross product of the diagonals."""
    nodes, faces, part = {}, [], None
    for line in open(path).read().splitlines():
        if line.startswith("*"):
            key = line.upper().replace(" ", "")
            part = "n" if key == "*NODE" else "f" if key.startswith("*ELEMENT") and "ELSET=FORM" in key else None
        elif part == "n":
            v = line.split(",")
            nodes[int(v[0])] = [float(t) for t in v[1:4]]
        elif part == "f":
            faces.append([int(t) for t in line.split(",")[1:5]])

    def normal(f):
        a, b, c, d = (nodes[n] for n in f)
        u, v = [c[i] - a[i] for i in range(3)], [d[i] - b[i] for i in range(3)]
        w = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        return [t / math.sqrt(sum(q * q for q in w)) for t in w]
    by_edge = {}
    for f in faces:
        for i in range(4):
            by_edge.setdefault(frozenset((f[i], f[(i + 1) % 4])), []).append(normal(f))
    best = (0.0, None)
    for edge, ns in by_edge.items():
        if len(ns) == 2:
            ang = math.degrees(math.acos(max(-1.0, min(1.0, sum(a * b for a, b in zip(*ns))))))
            if ang > best[0]:
                best = (ang, [sum(nodes[n][i] for n in edge) / 2 for i in range(3)])
    return best


if __name__ == "__main__":
    # python3 gen_decks.py 33.1 [N NZ OUT]: the committed decks (iso_plate.inp, indenter.inp),
    #   or only a CI-type indenter deck with a uniform N x N x NZ cushion written to OUT
    #   (benchmark sizes: N = 57, NZ = 4 gives about 52 k DOF);
    # python3 gen_decks.py c1 48.0 K OUT: the C1 indenter of the mesh study (README.md) with
    #   mesh level K (cells 40 / K mm under the ischial sphere), or `c1 48.0 N NZ OUT` with a
    #   uniform N x N x NZ cushion; `c1-nts …` the same with node-to-surface contact (the 300 k
    #   benchmark deck ccx can solve: on the 10 mm facets at N = 140 it stops at the first touch).
    # python3 gen_decks.py facets DECK: the largest angle between adjacent form facets.
    if sys.argv[1] == "facets":
        ang, mid = facet_angle(sys.argv[2])
        print(f"{sys.argv[2]}: largest angle between adjacent form facet normals {ang:.2f} deg "
              f"at the edge midpoint ({mid[0]:.2f}, {mid[1]:.2f}, {mid[2]:.2f})")
    elif sys.argv[1] in ("c1", "c1-nts"):
        depth, rest = float(sys.argv[2]), sys.argv[3:]
        kind = "NODE TO SURFACE" if sys.argv[1] == "c1-nts" else "SURFACE TO SURFACE"
        text = (indenter_c1(depth, uniform=(int(rest[0]), int(rest[1])), kind=kind) if len(rest) > 2
                else indenter_c1(depth, int(rest[0]), kind=kind))
        open(rest[-1], "w").write(text)
    elif len(sys.argv) > 4:
        open(sys.argv[4], "w").write(indenter(float(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])))
    else:
        open("iso_plate.inp", "w").write(iso_plate())
        open("indenter.inp", "w").write(indenter(float(sys.argv[1])))
