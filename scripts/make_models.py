#!/usr/bin/env python3
"""Writes the model files of the 3D scenes (examples/data/) and the small test models
(tests/data/): simple parts — ellipsoids, frusta, bent bars — put together, in the formats
Cad3Data reads (OBJ, OFF, PLY, STL). Run from the repository root: scripts/make_models.py"""
import math
import struct
import sys


class Mesh:
    def __init__(self):
        self.v, self.f = [], []

    def add(self, verts, faces):
        base = len(self.v)
        self.v += verts
        self.f += [[base + i for i in face] for face in faces]
        return self


def frame(axis):
    """Two unit vectors normal to axis (and to each other)."""
    ax = normalize(axis)
    helper = (1, 0, 0) if abs(ax[0]) < 0.9 else (0, 1, 0)
    e1 = normalize(cross(helper, ax))
    return e1, cross(ax, e1)


def normalize(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def ellipsoid(c, r, nu=16, nv=24):
    """Latitude rings from the south to the north pole; faces counter-clockwise from outside."""
    verts = [(c[0], c[1], c[2] - r[2])]
    for i in range(1, nu):
        phi = -math.pi / 2 + math.pi * i / nu
        for j in range(nv):
            th = 2 * math.pi * j / nv
            verts.append((c[0] + r[0] * math.cos(phi) * math.cos(th), c[1] + r[1] * math.cos(phi) * math.sin(th),
                          c[2] + r[2] * math.sin(phi)))
    verts.append((c[0], c[1], c[2] + r[2]))
    top = len(verts) - 1
    ring = lambda i, j: 1 + (i - 1) * nv + j % nv
    faces = [[0, ring(1, j + 1), ring(1, j)] for j in range(nv)]
    for i in range(1, nu - 1):
        faces += [[ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)] for j in range(nv)]
    faces += [[ring(nu - 1, j), ring(nu - 1, j + 1), top] for j in range(nv)]
    return verts, faces


def frustum(p, q, r1, r2, n=16):
    """A capped frustum of revolution from p (radius r1) to q (radius r2); r2 = 0 is a cone with
    one apex vertex."""
    axis = tuple(b - a for a, b in zip(p, q))
    e1, e2 = frame(axis)
    ring = lambda c, r: [tuple(c[k] + r * (math.cos(2 * math.pi * j / n) * e1[k] + math.sin(2 * math.pi * j / n) * e2[k])
                               for k in range(3)) for j in range(n)]
    verts = ring(p, r1)
    if r2 == 0:
        verts.append(tuple(q))
        faces = [[j, (j + 1) % n, n] for j in range(n)]
        return verts, faces + [list(reversed(range(n)))]
    verts += ring(q, r2)
    faces = [[j, (j + 1) % n, n + (j + 1) % n, n + j] for j in range(n)]
    faces += [list(reversed(range(n))), list(range(n, 2 * n))]
    return verts, faces


def bent_bar(center, radius, a0, a1, width, thickness, steps=24):
    """A bar of rectangular section bent along a circle in the xz-plane (a rocker), from angle a0
    to a1 measured from straight down, in the plane y = center[1]."""
    verts = []
    for i in range(steps + 1):
        a = a0 + (a1 - a0) * i / steps
        d = (math.sin(a), 0, -math.cos(a))
        for rr, yy in ((radius, -width / 2), (radius, width / 2), (radius - thickness, width / 2), (radius - thickness, -width / 2)):
            verts.append((center[0] + rr * d[0], center[1] + yy, center[2] + rr * d[2]))
    faces = []
    for i in range(steps):
        for k in range(4):
            a, b = 4 * i + k, 4 * i + (k + 1) % 4
            faces.append([a, b, b + 4, a + 4])
    faces += [[3, 2, 1, 0], [4 * steps, 4 * steps + 1, 4 * steps + 2, 4 * steps + 3]]
    return verts, faces


def box(lo, hi):
    verts = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    return verts, faces


def scaled(m, f):
    m.v = [tuple(f * x for x in p) for p in m.v]
    return m


def rotation(axis, degrees):
    """Rotation matrix about the x- or z-axis (right-hand rule), as rows."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "z":
        return ((c, -s, 0), (s, c, 0), (0, 0, 1))
    return ((1, 0, 0), (0, c, -s), (0, s, c))


def apply(r, p):
    return tuple(sum(r[i][k] * p[k] for k in range(3)) for i in range(3))


def transposed(r):
    return tuple(tuple(r[k][i] for k in range(3)) for i in range(3))


def rocking_horse():
    """About 6 units long (x), rockers of radius 6 about (0, 0, 6): at rest they touch z = 0
    (the parts are laid out at 2/3 of that and scaled)."""
    return scaled(rocking_horse_parts(), 1.5)


def rocking_horse_parts():
    m = Mesh()
    for y in (-0.55, 0.55):
        m.add(*bent_bar((0, y, 4), 4, -0.62, 0.62, 0.18, 0.16))
    m.add(*frustum((-1.6, 0, 0.55), (1.6, 0, 0.55), 0.07, 0.07, 10))  # cross bars of the rockers
    m.add(*frustum((-1.2, -0.55, 0.3), (-1.2, 0.55, 0.3), 0.08, 0.08, 10))
    m.add(*frustum((1.2, -0.55, 0.3), (1.2, 0.55, 0.3), 0.08, 0.08, 10))
    m.add(*ellipsoid((0, 0, 1.75), (1.15, 0.42, 0.45), 18, 28))  # body
    for x in (-0.75, 0.75):
        for y in (-0.28, 0.28):
            m.add(*frustum((x, y, 1.6), (x * 1.45, y * 1.9, 0.25), 0.13, 0.09, 12))  # legs
    m.add(*frustum((0.85, 0, 1.95), (1.35, 0, 2.75), 0.26, 0.2, 16))  # neck
    m.add(*ellipsoid((1.6, 0, 2.85), (0.5, 0.2, 0.24), 14, 22))  # head
    m.add(*frustum((1.45, -0.1, 3.0), (1.4, -0.12, 3.3), 0.07, 0.0, 8))  # ears
    m.add(*frustum((1.45, 0.1, 3.0), (1.4, 0.12, 3.3), 0.07, 0.0, 8))
    m.add(*frustum((1.05, 0, 2.9), (1.2, 0, 2.25), 0.07, 0.05, 8))  # mane
    m.add(*frustum((-1.1, 0, 1.9), (-1.65, 0, 1.0), 0.12, 0.03, 10))  # tail
    m.add(*ellipsoid((-0.1, 0, 2.22), (0.4, 0.3, 0.08), 8, 20))  # saddle
    return m


def teddy():
    """A seated teddy about 50 units high (the handbook scales its model by 0.08)."""
    m = Mesh()
    m.add(*ellipsoid((0, 0, 15), (11, 9, 14), 18, 28))  # body: its lowest point and the legs' at z = 1
    m.add(*ellipsoid((0, 0, 36), (8.5, 8, 8), 16, 24))  # head
    m.add(*ellipsoid((0, -7.5, 34.5), (3.5, 3, 2.5), 10, 16))  # snout
    m.add(*ellipsoid((0, -10.2, 35.2), (1.2, 0.8, 1), 6, 10))  # nose
    for x in (-6, 6):
        m.add(*ellipsoid((x, 0, 43), (2.8, 1.6, 2.8), 10, 16))  # ears
        m.add(*ellipsoid((x * 1.6, -3, 20), (3.2, 3.2, 9), 12, 18))  # arms
        m.add(*ellipsoid((x, -8, 5), (4, 9, 4), 12, 18))  # legs
        m.add(*ellipsoid((x, -16.5, 5), (3.6, 1.2, 3.6), 8, 14))  # soles
    return m


def askew_teddy():
    """The teddy as the file holds it: lying askew, so that the handbook's listing of
    manipulate_camera5 — scale 0.08, Rotate( Zaxis, 60 ), Rotate( Xaxis, 97 ), Rotate( Zaxis, 50 ),
    Translate( -1, 0, 1.61 ) — seats it with its bottom and both legs on the floor z = 0."""
    m = scaled(teddy(), 0.08)
    low = min(p[2] for p in m.v)
    face = rotation("z", 135)  # from looking along -y to looking toward the scene's eye (18, 18, 12)
    seated = [apply(face, (x, y, z - low)) for x, y, z in m.v]
    r = rotation("z", 50)
    for axis, deg in (("x", 97), ("z", 60)):
        r = tuple(tuple(sum(r[i][k] * rotation(axis, deg)[k][j] for k in range(3)) for j in range(3)) for i in range(3))
    back = transposed(r)  # the inverse of Rz(50)·Rx(97)·Rz(60)
    t = (-1, 0, 1.61)
    m.v = [tuple(x / 0.08 for x in apply(back, (p[0] - t[0], p[1] - t[1], p[2] - t[2]))) for p in seated]
    return m


def lying(m):
    """Turned from standing along z to lying along x, resting on z = 0, centred over the origin."""
    m.v = [(z, x, y) for x, y, z in m.v]
    low = min(p[2] for p in m.v)
    cx = (min(p[0] for p in m.v) + max(p[0] for p in m.v)) / 2
    cy = (min(p[1] for p in m.v) + max(p[1] for p in m.v)) / 2
    m.v = [(x - cx, y - cy, z - low) for x, y, z in m.v]
    return m


def compass():
    """A drafting compass lying on the table: handle, hinge and two legs, about 120 units long
    (the scenes scale it by 0.08)."""
    return lying(standing_compass())


def standing_compass():
    m = Mesh()
    m.add(*frustum((0, 0, 118), (0, 0, 100), 3, 3, 16))  # handle
    m.add(*frustum((0, -6, 96), (0, 6, 96), 7, 7, 24))  # hinge
    m.add(*frustum((-3, 0, 92), (-24, 0, 6), 3.2, 2, 12))  # legs
    m.add(*frustum((3, 0, 92), (24, 0, 6), 3.2, 2, 12))
    m.add(*frustum((-24, 0, 6), (-25.5, 0, 0), 1.2, 0.0, 10))  # needle
    m.add(*frustum((24, 0, 6), (25.5, 0, 0), 1.6, 0.5, 10))  # lead
    m.add(*frustum((-15, 0, 50), (15, 0, 50), 1.2, 1.2, 10))  # screw
    return m


def kardan():
    """A universal (cardan) joint lying on the table: two shafts with forks and the cross."""
    return lying(standing_kardan())


def standing_kardan():
    m = Mesh()
    m.add(*frustum((0, 0, -60), (0, 0, -22), 8, 8, 24))  # lower shaft
    m.add(*box((-14, -4, -24), (14, 4, -18)))  # its fork
    m.add(*box((-14, -4, -18), (-10, 4, 4)))
    m.add(*box((10, -4, -18), (14, 4, 4)))
    m.add(*frustum((0, 0, 22), (0, 0, 60), 8, 8, 24))  # upper shaft, turned by 90°
    m.add(*box((-4, -14, 18), (4, 14, 24)))
    m.add(*box((-4, -14, -4), (4, -10, 18)))
    m.add(*box((-4, 10, -4), (4, 14, 18)))
    m.add(*frustum((-14, 0, 0), (14, 0, 0), 3, 3, 16))  # the cross
    m.add(*frustum((0, -14, 0), (0, 14, 0), 3, 3, 16))
    m.add(*box((-5, -5, -5), (5, 5, 5)))
    return m


def triangles(m):
    for face in m.f:
        for k in range(1, len(face) - 1):
            yield face[0], face[k], face[k + 1]


def write_obj(m, path, name):
    with open(path, "w") as out:
        out.write(f"# {name}: made by scripts/make_models.py\no {name}\n")
        out.writelines(f"v {x:.6g} {y:.6g} {z:.6g}\n" for x, y, z in m.v)
        out.writelines("f " + " ".join(str(i + 1) for i in face) + "\n" for face in m.f)


def write_off(m, path, name):
    with open(path, "w") as out:
        out.write(f"OFF\n# {name}: made by scripts/make_models.py\n{len(m.v)} {len(m.f)} 0\n")
        out.writelines(f"{x:.6g} {y:.6g} {z:.6g}\n" for x, y, z in m.v)
        out.writelines(f"{len(face)} " + " ".join(map(str, face)) + "\n" for face in m.f)


def write_ply(m, path, name):
    with open(path, "w") as out:
        out.write(f"ply\nformat ascii 1.0\ncomment {name}: made by scripts/make_models.py\n"
                  f"element vertex {len(m.v)}\nproperty float x\nproperty float y\nproperty float z\n"
                  f"element face {len(m.f)}\nproperty list uchar int vertex_indices\nend_header\n")
        out.writelines(f"{x:.6g} {y:.6g} {z:.6g}\n" for x, y, z in m.v)
        out.writelines(f"{len(face)} " + " ".join(map(str, face)) + "\n" for face in m.f)


def write_stl(m, path, name, binary):
    tris = list(triangles(m))
    def normal(t):
        a, b, c = (m.v[i] for i in t)
        n = cross(tuple(b[k] - a[k] for k in range(3)), tuple(c[k] - a[k] for k in range(3)))
        length = math.sqrt(sum(x * x for x in n)) or 1
        return tuple(x / length for x in n)
    if binary:
        with open(path, "wb") as out:
            out.write(f"{name}: made by scripts/make_models.py".encode().ljust(80, b" "))
            out.write(struct.pack("<I", len(tris)))
            for t in tris:
                out.write(struct.pack("<3f", *normal(t)))
                for i in t:
                    out.write(struct.pack("<3f", *m.v[i]))
                out.write(b"\0\0")
        return
    with open(path, "w") as out:
        out.write(f"solid {name}\n")
        for t in tris:
            out.write("facet normal %g %g %g\nouter loop\n" % normal(t))
            out.writelines("vertex %g %g %g\n" % m.v[i] for i in t)
            out.write("endloop\nendfacet\n")
        out.write(f"endsolid {name}\n")


def main():
    write_obj(rocking_horse(), "examples/data/rocking_horse.obj", "rocking_horse")
    write_off(askew_teddy(), "examples/data/teddy.off", "teddy")
    write_ply(compass(), "examples/data/compass.ply", "compass")
    write_stl(kardan(), "examples/data/kardan_complete.stl", "kardan_complete", binary=True)
    # Test models: the box [0, 1] × [0, 2] × [0, 3] (8 vertices, 6 rectangles = 12 triangles) in every format,
    # and a tetrahedron in binary STL.
    cube = Mesh().add(*box((0, 0, 0), (1, 2, 3)))
    write_obj(cube, "tests/data/cube.obj", "cube")
    write_off(cube, "tests/data/cube.off", "cube")
    write_ply(cube, "tests/data/cube.ply", "cube")
    write_stl(cube, "tests/data/cube.stl", "cube", binary=False)
    tetra = Mesh().add([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    write_stl(tetra, "tests/data/tetrahedron_binary.stl", "tetrahedron", binary=True)
    with open("tests/data/corrupt.ply", "w") as out:  # the header promises more than follows
        out.write("ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0\n")
    with open("tests/data/corrupt.obj", "w") as out:  # faces that use vertices that do not exist
        out.write("v 0 0 0\nv 1 0 0\nf 1 2 7\nf 3 4 5\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
