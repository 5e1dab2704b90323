#!/usr/bin/env python3
"""Writes the drawing meshes of the shipped scenes as OBJ files (with MTL colours for hulls).

Every mesh is in its body's frame (the vessel frame for hulls), in metres, as the scene models
the body: the sizes below are the scenes' own. Run from anywhere: `python3 assets/make_assets.py`;
the files are written next to this script. Deterministic: the same script writes the same bytes.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Mesh:
    def __init__(self):
        self.v = []
        self.groups = []  # (material or None, [faces])

    def group(self, material=None):
        self.groups.append((material, []))

    def add(self, pts, faces):
        base = len(self.v) + 1
        self.v.extend(pts)
        if not self.groups:
            self.group()
        self.groups[-1][1].extend([[base + i for i in f] for f in faces])

    def write(self, name, mtl=None):
        path = os.path.join(HERE, name)
        with open(path, "w") as f:
            f.write("# liftplan drawing mesh, written by assets/make_assets.py; metres, body frame\n")
            if mtl:
                f.write("mtllib %s\n" % mtl)
            for p in self.v:
                f.write("v %.4f %.4f %.4f\n" % tuple(p))
            for material, faces in self.groups:
                if material:
                    f.write("usemtl %s\n" % material)
                for face in faces:
                    f.write("f " + " ".join(str(i) for i in face) + "\n")


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def mul(a, s):
    return [x * s for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return [x / n for x in a]


def hexahedron(m, c):
    """Eight corners in the order (-,-,-) (+,-,-) (+,+,-) (-,+,-) then the same at +z."""
    m.add(c, [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])


def box(m, centre, size):
    hx, hy, hz = [s / 2 for s in size]
    x, y, z = centre
    hexahedron(m, [[x - hx, y - hy, z - hz], [x + hx, y - hy, z - hz], [x + hx, y + hy, z - hz],
                   [x - hx, y + hy, z - hz], [x - hx, y - hy, z + hz], [x + hx, y - hy, z + hz],
                   [x + hx, y + hy, z + hz], [x - hx, y + hy, z + hz]])


def beam(m, p0, p1, w, h, w1=None, h1=None, up=(0, 0, 1)):
    """A box-section member from p0 to p1: w across (side), h along `up`; tapering to w1, h1."""
    w1 = w if w1 is None else w1
    h1 = h if h1 is None else h1
    d = unit(sub(p1, p0))
    side = cross(up, d)
    if sum(x * x for x in side) < 1e-9:
        side = cross([1, 0, 0], d)
    side = unit(side)
    upv = cross(d, side)
    c = []
    for p, ww, hh in ((p0, w, h), (p1, w1, h1)):
        for sy, sz in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            c.append(add(p, add(mul(side, sy * ww / 2), mul(upv, sz * hh / 2))))
    # Reorder to the hexahedron convention: x along the member.
    a = c[0:4]
    b = c[4:8]
    hexahedron(m, [a[0], b[0], b[3], a[3], a[1], b[1], b[2], a[2]])


def cylinder(m, p0, p1, r, n=20):
    d = unit(sub(p1, p0))
    ref = [0, 0, 1] if abs(d[2]) < 0.9 else [1, 0, 0]
    u = unit(cross(d, ref))
    v = cross(d, u)
    pts = []
    for p in (p0, p1):
        for i in range(n):
            a = 2 * math.pi * i / n
            pts.append(add(p, add(mul(u, r * math.cos(a)), mul(v, r * math.sin(a)))))
    pts.append(p0)
    pts.append(p1)
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces.append([i, j, n + j, n + i])
        faces.append([2 * n, j, i])
        faces.append([2 * n + 1, n + i, n + j])
    m.add(pts, faces)


# --- Hulls -------------------------------------------------------------------------------------

def hull(name, length, beam_, depth, centre, bow_fraction, stern_rake=0.0, pontoon=False):
    """A ship hull: parallel body, a bow that narrows (and rakes) to the stem, a flat deck.

    The hull fills the scene's hull box: x from centre-L/2 (stern) to centre+L/2 (stem)."""
    m = Mesh()
    x0 = centre[0] - length / 2
    x1 = centre[0] + length / 2
    zb = centre[2] - depth / 2
    zt = centre[2] + depth / 2
    hb = beam_ / 2
    n = 10
    bow_len = bow_fraction * length
    # Sections from stern to stem: (x, half-beam at deck, half-beam at keel, keel z).
    sections = [(x0, hb, hb * (0.9 if not pontoon else 1.0), zb + stern_rake * depth)]
    sections.append((x0 + 0.06 * length, hb, hb, zb))
    sections.append((x1 - bow_len, hb, hb, zb))
    for i in range(1, n + 1):
        t = i / n
        x = x1 - bow_len * (1 - t)
        if pontoon:
            # A raked bow: the bottom rises towards the bow, the sides stay.
            sections.append((x, hb, hb, zb + 0.55 * depth * t * t))
        else:
            deck_hb = hb * math.sqrt(max(0.0, 1 - t ** 2.2)) if i < n else 0.06 * hb
            keel_hb = hb * math.sqrt(max(0.0, 1 - min(1.0, t * 1.35) ** 1.6)) if i < n else 0.02
            sections.append((x, max(deck_hb, 0.05), max(keel_hb, 0.02), zb + 0.15 * depth * t))
    # Hull sides and bottom.
    m.group("hull")
    pts = []
    for x, dh, kh, kz in sections:
        pts += [[x, -kh, kz], [x, kh, kz], [x, dh, zt], [x, -dh, zt]]
    faces = []
    for i in range(len(sections) - 1):
        a = 4 * i
        b = 4 * (i + 1)
        faces.append([a + 0, b + 0, b + 1, a + 1])  # bottom
        faces.append([a + 1, b + 1, b + 2, a + 2])  # port side
        faces.append([a + 3, b + 3, b + 0, a + 0])  # starboard side
    faces.append([0, 1, 2, 3][::-1])  # transom
    last = 4 * (len(sections) - 1)
    faces.append([last, last + 1, last + 2, last + 3])  # stem
    m.add(pts, faces)
    # Deck, a little above the sheer line so it reads as its own surface.
    m.group("deck")
    deck = []
    for x, dh, kh, kz in sections:
        deck += [[x, -dh * 0.985, zt + 0.03], [x, dh * 0.985, zt + 0.03]]
    dfaces = []
    for i in range(len(sections) - 1):
        a = 2 * i
        b = 2 * (i + 1)
        dfaces.append([a, b, b + 1, a + 1])
    m.add(deck, dfaces)
    # Bulwark / coaming strips along the deck edge.
    m.group("trim")
    for i in range(len(sections) - 1):
        xa, da = sections[i][0], sections[i][1]
        xb, db = sections[i + 1][0], sections[i + 1][1]
        for s in (-1, 1):
            beam(m, [xa, s * da, zt + 0.5], [xb, s * db, zt + 0.5], 0.25, 1.0)
    m.write(name + ".obj", name + ".mtl")
    with open(os.path.join(HERE, name + ".mtl"), "w") as f:
        f.write("# liftplan hull colours, written by assets/make_assets.py\n")
        f.write("newmtl hull\nKd 0.22 0.27 0.34\n")
        f.write("newmtl deck\nKd 0.56 0.57 0.55\n")
        f.write("newmtl trim\nKd 0.80 0.81 0.80\n")


# --- Crane parts -------------------------------------------------------------------------------

def lattice_boom(name, length, width, height, chord, panel):
    """A lattice boom along x from 0 to `length`: four chords, diagonals, heel and tip plates."""
    m = Mesh()
    ys = (-width / 2 + chord / 2, width / 2 - chord / 2)
    zs = (-height / 2 + chord / 2, height / 2 - chord / 2)
    for y in ys:
        for z in zs:
            beam(m, [0.0, y, z], [length, y, z], chord, chord)
    k = max(2, int(round(length / panel)))
    step = length / k
    lace = chord * 0.55
    for i in range(k):
        xa = i * step
        xb = (i + 1) * step
        for y in ys:  # side faces
            beam(m, [xa, y, zs[i % 2]], [xb, y, zs[(i + 1) % 2]], lace, lace, up=(0, 1, 0))
        for z in zs:  # top and bottom faces
            beam(m, [xa, ys[i % 2], z], [xb, ys[(i + 1) % 2], z], lace, lace)
        for y in ys:  # verticals
            beam(m, [xa, y, zs[0]], [xa, y, zs[1]], lace, lace, up=(1, 0, 0))
    box(m, [0.15, 0, 0], [0.3, width, height])
    box(m, [length - 0.25, 0, 0], [0.5, width * 0.8, height * 0.8])
    cylinder(m, [0.0, -width / 2 - 0.1, 0], [0.0, width / 2 + 0.1, 0], chord * 0.7)
    m.write(name + ".obj")


def box_boom(name, length, w0, h0, w1, h1, heel_lug=True):
    """A tapered box boom along x from 0 to `length`, heel pin across y at the origin."""
    m = Mesh()
    beam(m, [0.0, 0, 0], [length, 0, 0], w0, h0, w1, h1)
    if heel_lug:
        cylinder(m, [0.0, -w0 / 2 - 0.15, 0], [0.0, w0 / 2 + 0.15, 0], 0.3 * h0)
    # Stiffener bands every few metres.
    k = int(length // 5)
    for i in range(1, k + 1):
        x = i * length / (k + 1)
        t = x / length
        w = w0 + (w1 - w0) * t
        h = h0 + (h1 - h0) * t
        box(m, [x, 0, 0], [0.12, w * 1.04, h * 1.04])
    m.write(name + ".obj")


def aframe(name, length, heel_half, apex_half, leg, depth):
    """Sheer-leg A-frame along x from the heel pins (x = 0) to the apex (x = length)."""
    m = Mesh()
    for s in (-1, 1):
        beam(m, [0.0, s * heel_half, 0], [length, s * apex_half, 0], leg, depth, leg * 0.85,
             depth * 0.8)
        cylinder(m, [0.0, s * heel_half - 1.0, 0], [0.0, s * heel_half + 1.0, 0], 0.8)
    # Apex beam and block hangers.
    box(m, [length, 0, 0], [3.0, 2 * apex_half + 2.0, depth * 1.1])
    # Cross braces and diagonals.
    marks = [0.3, 0.55, 0.8]
    half = lambda t: heel_half + (apex_half - heel_half) * t
    for t in marks:
        beam(m, [length * t, -half(t), 0], [length * t, half(t), 0], 1.0, 1.2, up=(1, 0, 0))
    for a, b in ((0.3, 0.55), (0.55, 0.8)):
        beam(m, [length * a, -half(a), 0], [length * b, half(b), 0], 0.7, 0.9)
        beam(m, [length * a, half(a), 0], [length * b, -half(b), 0], 0.7, 0.9)
    m.write(name + ".obj")


def fly_jib(name, length, half, chord):
    """Twin-chord fly jib along x from its heel (x = 0) to the tip (x = length)."""
    m = Mesh()
    for s in (-1, 1):
        beam(m, [0.0, s * half, 0], [length, s * half, 0], chord, chord * 1.2, chord * 0.8,
             chord)
        cylinder(m, [0.0, s * half - 0.8, 0], [0.0, s * half + 0.8, 0], 0.6)
    k = 5
    for i in range(k + 1):
        x = length * i / k
        beam(m, [x, -half, 0], [x, half, 0], 0.6, 0.8, up=(1, 0, 0))
        if i < k:
            beam(m, [x, -half, 0], [length * (i + 1) / k, half, 0], 0.45, 0.6)
    box(m, [length, 0, 0], [1.6, 2 * half + 1.4, chord * 1.1])
    m.write(name + ".obj")


def e4_house(name):
    """E4 house (6 x 6 x 20 m, slews on the column): machinery house and a two-leg gantry."""
    m = Mesh()
    box(m, [0, 0, 3.0], [6.0, 6.0, 6.0])            # machinery house
    box(m, [1.8, -2.2, 7.2], [2.2, 1.6, 2.4])      # operator's cab
    for s in (-1, 1):
        beam(m, [-2.2, s * 2.4, 6.0], [-0.6, s * 1.0, 20.0], 0.9, 0.9, 0.6, 0.6, up=(1, 0, 0))
        beam(m, [2.2, s * 2.4, 6.0], [-0.6, s * 1.0, 20.0], 0.7, 0.7, 0.5, 0.5, up=(1, 0, 0))
    box(m, [-0.6, 0, 20.0], [1.6, 2.8, 0.8])        # gantry head
    m.write(name + ".obj")


def column(name, radius, height):
    m = Mesh()
    cylinder(m, [0, 0, 0], [0, 0, height], radius, 32)
    cylinder(m, [0, 0, height - 0.4], [0, 0, height], radius * 1.15, 32)  # slew ring
    cylinder(m, [0, 0, 0], [0, 0, 0.5], radius * 1.25, 32)                # foot flange
    m.write(name + ".obj")


def hook_block(name, size, sheaves=1):
    """A hook block filling the box `size` centred at the origin: block with cheek plates and
    sheave(s) in the upper part, a swivel and a hook below."""
    lx, ly, lz = size
    m = Mesh()
    top = lz / 2
    block_h = 0.58 * lz
    zc = top - block_h / 2
    # Cheek plates (port and starboard) and the sheaves between them.
    for s in (-1, 1):
        box(m, [0, s * (ly / 2 - 0.06 * ly), zc], [lx, 0.12 * ly, block_h])
    for i in range(sheaves):
        y = (i - (sheaves - 1) / 2) * (0.7 * ly / max(1, sheaves))
        cylinder(m, [0, y - 0.3 * ly / max(1, sheaves), zc + 0.05 * lz],
                 [0, y + 0.3 * ly / max(1, sheaves), zc + 0.05 * lz], 0.42 * lx)
    box(m, [0, 0, top - block_h + 0.05 * lz], [0.8 * lx, 0.8 * ly, 0.1 * lz])  # crosshead
    # Swivel and hook: a shank and a curved hook of square section.
    shank_top = top - block_h
    cylinder(m, [0, 0, shank_top], [0, 0, shank_top - 0.12 * lz], 0.12 * lx)
    r = 0.17 * lz
    cz = -lz / 2 + r + 0.05 * lz
    t = 0.09 * lx + 0.05 * lz
    prev = [0, 0, shank_top - 0.12 * lz]
    pts = [[0.0, 0.0, cz + r]]
    for i in range(0, 11):
        a = math.pi / 2 + i * (1.6 * math.pi) / 10
        pts.append([r * math.cos(a), 0.0, cz + r * math.sin(a)])
    beam(m, prev, pts[0], t, t, up=(0, 1, 0))
    for a, b in zip(pts[:-1], pts[1:]):
        beam(m, a, b, t, t, up=(0, 1, 0))
    m.write(name + ".obj")


def topside(name, size):
    """Platform topside module, top at z = 0: three decks on columns, equipment on top."""
    lx, ly, lz = size
    m = Mesh()
    for z, t in ((-lz + 0.6, 1.2), (-lz / 2, 0.8), (-0.5, 1.0)):
        box(m, [0, 0, z], [lx, ly, t])
    for sx in (-1, 0, 1):
        for sy in (-1, 1):
            box(m, [sx * (lx / 2 - 0.7), sy * (ly / 2 - 0.7), -lz / 2], [1.2, 1.2, lz])
    box(m, [-lx * 0.25, -ly * 0.2, -lz * 0.72], [lx * 0.35, ly * 0.45, lz * 0.35])
    box(m, [lx * 0.2, ly * 0.15, -lz * 0.25], [lx * 0.3, ly * 0.4, lz * 0.42])
    cylinder(m, [lx * 0.3, -ly * 0.28, -lz / 2], [lx * 0.3, -ly * 0.28, -0.9], 1.6)
    m.write(name + ".obj")


def main():
    # Hulls, in each scene's vessel frame (hull box: length, beam, depth, centre).
    hull("e4_vessel_hull", 90.0, 20.0, 8.0, (0.0, 0.0, -4.0), 0.2, stern_rake=0.25)
    hull("fpso_hull", 260.0, 41.0, 26.0, (-60.0, 0.0, -1.0), 0.08, stern_rake=0.15)
    hull("ocv_hull", 130.0, 25.0, 12.0, (0.0, 0.0, 4.0), 0.22, stern_rake=0.3)
    hull("sheer_leg_pontoon", 70.0, 32.0, 6.0, (0.0, 0.0, 3.0), 0.12, pontoon=True)
    # E4 crane (scenes/e4_simple_crane.yaml).
    column("e4_column", 1.5, 10.0)
    e4_house("e4_house")
    lattice_boom("e4_jib", 20.0, 1.5, 1.5, 0.22, 2.0)
    hook_block("hook_block_1x1x1.5", (1.0, 1.0, 1.5))
    # FPSO crane (scenes/fpso_crane.yaml).
    box_boom("fpso_boom", 45.382, 2.5, 2.5, 1.3, 1.4)
    hook_block("hook_block_0.6x0.6x0.6", (0.6, 0.6, 0.6))
    # Knuckle-boom crane (scenes/knuckle_boom.yaml).
    box_boom("knuckle_main_boom", 22.0, 2.5, 2.0, 2.1, 1.8)
    box_boom("knuckle_jib", 17.0, 2.0, 1.6, 1.5, 1.3)
    hook_block("hook_block_1x1x1.2", (1.0, 1.0, 1.2))
    # Sheer leg (scenes/sheer_leg_platform.yaml).
    aframe("sheer_leg_aframe", 55.0, 11.0, 7.0, 2.4, 3.0)
    fly_jib("sheer_leg_fly_jib", 30.0, 5.0, 1.6)
    hook_block("hook_block_3x2x3", (3.0, 2.0, 3.0), sheaves=4)
    hook_block("hook_block_2x1.5x3", (2.0, 1.5, 3.0), sheaves=3)
    topside("topside_26x20x10", (26.0, 20.0, 10.0))


if __name__ == "__main__":
    main()
