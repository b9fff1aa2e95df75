#!/usr/bin/env python3
"""Write bracket.obj: an L-shaped bracket, in millimetres, for hierarchies/bracket_6dof.hier.

A base plate 200 x 100 x 20 mm and an upright plate 15 x 100 x 140 mm at one end of it, one
closed surface. Every face is cut into squares of at most 20 mm (two triangles each), so that
the mesh has a few hundred triangles, like a scanned part. The origin is on the base plate's top
face, 100 mm from either end, midway across: the point the hierarchy's goal reaches.

Run from this directory: python3 bracket.py > bracket.obj
A finer mesh for benchmarks: python3 bracket.py 5.6 > bracket_fine.obj (cut at 5.6 mm: about 5 000
triangles).
"""

import math
import sys

L, W, T, H, U = 200.0, 100.0, 20.0, 140.0, 15.0  # base length, width, thickness; upright height, thickness
STEP = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
X0, Z0 = -100.0, -T  # the L's corner at the origin's offset

vertices = []
faces = []


def vertex(p):
    vertices.append(p)
    return len(vertices)


def quad(origin, u, v, nu, nv):
    """A rectangle origin + s u + t v (s, t in [0, 1]), cut into nu x nv squares; its triangles
    wind counter-clockwise seen from the side u x v points to."""
    grid = [
        [vertex(tuple(origin[k] + u[k] * i / nu + v[k] * j / nv for k in range(3))) for j in range(nv + 1)]
        for i in range(nu + 1)
    ]
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]
            faces.append((a, b, c))
            faces.append((a, c, d))


def rect(origin, u, v):
    nu = max(1, math.ceil(math.dist((0, 0, 0), u) / STEP))
    nv = max(1, math.ceil(math.dist((0, 0, 0), v) / STEP))
    quad(origin, u, v, nu, nv)


y0, y1 = -W / 2, W / 2
# Bottom (facing -z).
rect((X0, y0, Z0), (0, W, 0), (L, 0, 0))
# Top of the base beyond the upright (facing +z).
rect((X0 + U, y0, 0), (L - U, 0, 0), (0, W, 0))
# The base's far end (facing +x).
rect((X0 + L, y0, Z0), (0, W, 0), (0, 0, T))
# The upright's outer face (facing -x).
rect((X0, y0, Z0), (0, 0, H), (0, W, 0))
# The upright's inner face (facing +x).
rect((X0 + U, y0, 0), (0, W, 0), (0, 0, H - T))
# The upright's top (facing +z).
rect((X0, y0, Z0 + H), (U, 0, 0), (0, W, 0))
# The two L-shaped sides (facing -y and +y), each as the base's and the upright's rectangles.
for y, sign in ((y0, -1), (y1, 1)):
    for (ox, oz, dx, dz) in ((X0, Z0, L, T), (X0, 0.0, U, H - T)):
        if sign < 0:
            rect((ox, y, oz), (dx, 0, 0), (0, 0, dz))
        else:
            rect((ox, y, oz), (0, 0, dz), (dx, 0, 0))

print(f"# written by bracket.py (squares of at most {STEP:g} mm); an L-shaped bracket in millimetres")
print(f"# {len(vertices)} vertices, {len(faces)} triangles")
for p in vertices:
    print("v {:g} {:g} {:g}".format(*p))
for f in faces:
    print("f {} {} {}".format(*f))
