#!/usr/bin/env python3
"""Convert the benchmark's objects from pybullet_data (pybullet 3.2.7 on PyPI, zlib licence; see
LICENSE-pybullet_data) into meshes in metres and write their hierarchies. Run once:

    pip download pybullet==3.2.7 --no-deps --only-binary=:all: -d /tmp/pb
    python3 -m zipfile -e /tmp/pb/pybullet-3.2.7-*.whl /tmp/pb/x
    python3 benchmarks/objects/convert.py /tmp/pb/x/pybullet_data

Each object is its URDF's visual mesh at the URDF's scale and origin, moved so that its
bounding box is centred on x = y = 0 with its lowest point at z = 0, and simplified by vertex
clustering where it has more than 5 000 triangles. `random_urdfs` 500-999 are left out on
purpose: they stay for checks nobody tuned for.
"""

import math
import os
import re
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
MAX_TRIANGLES = 5000
NAMED = [
    ("duck", "duck_vhacd.urdf"),
    ("teddy", "teddy_vhacd.urdf"),
    ("lego", "lego/lego.urdf"),
    ("jenga", "jenga/jenga.urdf"),
    ("mug", "objects/mug.urdf"),
]
# soccerball.urdf is left out: at its URDF's scale it is 1 m across, no table-top object.
RANDOM = [f"{k:03d}" for k in range(0, 15)]
# The table's top, and the probe's radius the hierarchies use.
TABLE_TOP = 0.75
BALL = 0.005


def read_obj(path):
    vertices, triangles = [], []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append(tuple(float(x) for x in parts[1:4]))
            elif parts[0] == "f":
                idx = []
                for p in parts[1:]:
                    i = int(p.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(vertices) + i)
                for k in range(1, len(idx) - 1):
                    triangles.append((idx[0], idx[k], idx[k + 1]))
    return vertices, triangles


def rotation(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def visual_mesh(urdf):
    root = ET.parse(urdf).getroot()
    visual = root.find(".//visual")
    mesh = visual.find("geometry/mesh")
    origin = visual.find("origin")
    scale = [float(s) for s in (mesh.get("scale") or "1 1 1").split()]
    xyz = [float(s) for s in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
    rpy = [float(s) for s in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
    return os.path.join(os.path.dirname(urdf), mesh.get("filename")), scale, xyz, rpy


def simplify(vertices, triangles):
    """Vertex clustering on a grid, coarser until at most MAX_TRIANGLES remain."""
    lo = [min(v[k] for v in vertices) for k in range(3)]
    hi = [max(v[k] for v in vertices) for k in range(3)]
    span = max(hi[k] - lo[k] for k in range(3))
    cells = 200
    while True:
        size = span / cells
        index, merged, sums = {}, [], []
        remap = []
        for v in vertices:
            key = tuple(int((v[k] - lo[k]) / size) for k in range(3))
            if key not in index:
                index[key] = len(sums)
                sums.append([0.0, 0.0, 0.0, 0])
            s = sums[index[key]]
            s[0] += v[0]; s[1] += v[1]; s[2] += v[2]; s[3] += 1
            remap.append(index[key])
        merged = [(s[0] / s[3], s[1] / s[3], s[2] / s[3]) for s in sums]
        seen, out = set(), []
        for t in triangles:
            a, b, c = (remap[i] for i in t)
            if a == b or b == c or a == c:
                continue
            key = tuple(sorted((a, b, c)))
            if key in seen:
                continue
            seen.add(key)
            out.append((a, b, c))
        if len(out) <= MAX_TRIANGLES:
            used = sorted({i for t in out for i in t})
            new = {old: k for k, old in enumerate(used)}
            return [merged[i] for i in used], [tuple(new[i] for i in t) for t in out]
        cells = int(cells * 0.8)


def convert(name, urdf):
    path, scale, xyz, rpy = visual_mesh(urdf)
    vertices, triangles = read_obj(path)
    R = rotation(rpy)
    placed = []
    for v in vertices:
        s = [v[k] * scale[k] for k in range(3)]
        placed.append(tuple(sum(R[i][k] * s[k] for k in range(3)) + xyz[i] for i in range(3)))
    used = sorted({i for t in triangles for i in t})
    keep = {old: k for k, old in enumerate(used)}
    placed = [placed[i] for i in used]
    triangles = [tuple(keep[i] for i in t) for t in triangles]
    original = len(triangles)
    if len(triangles) > MAX_TRIANGLES:
        placed, triangles = simplify(placed, triangles)
    lo = [min(v[k] for v in placed) for k in range(3)]
    hi = [max(v[k] for v in placed) for k in range(3)]
    centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]]
    placed = [(v[0] - centre[0], v[1] - centre[1], v[2] - centre[2]) for v in placed]
    os.makedirs(os.path.join(HERE, "meshes"), exist_ok=True)
    with open(os.path.join(HERE, "meshes", f"{name}.obj"), "w") as f:
        f.write(f"# {name}: pybullet_data {os.path.relpath(urdf, sys.argv[1])}, visual mesh at its URDF's scale, in metres\n")
        for v in placed:
            f.write("v %.6f %.6f %.6f\n" % v)
        for t in triangles:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
    size = [hi[k] - lo[k] for k in range(3)]
    radius = max(math.hypot(v[0], v[1]) for v in placed)
    return {"name": name, "urdf": os.path.relpath(urdf, sys.argv[1]), "size": size, "radius": radius,
            "triangles": len(triangles), "original": original}


def hierarchy(obj, level):
    """A hierarchy for one object on the table: where it stands (x, y) and its yaw."""
    name, h, r = obj["name"], obj["size"][2], obj["radius"]
    if level == "local":
        priors = ("uniform(-2 cm, 2 cm)", "uniform(-2 cm, 2 cm)", "uniform(-15 deg, 15 deg)")
        reach = 0.02
    else:
        priors = ("uniform(-8 cm, 8 cm)", "uniform(-8 cm, 8 cm)", "uniform(-180 deg, 180 deg)")
        reach = 0.08
    # Side touches at two heights within the object, from a ring outside every place it may be.
    ring = r + reach + 0.03
    z_low = TABLE_TOP + max(min(0.3 * h, h - 0.004), 0.004)
    z_high = TABLE_TOP + max(min(0.7 * h, h - 0.004), 0.004)
    top = TABLE_TOP + h + 0.05
    span = r + reach
    cm = lambda v: f"{v * 100:.1f} cm"
    return f"""// {name}_{level}.hier — the benchmark's {name} ({obj['urdf']} in pybullet_data) on a table,
// {'near where it is expected' if level == 'local' else 'anywhere within 8 cm of the middle, in any yaw'}.
// Written by benchmarks/objects/convert.py; the mesh is meshes/{name}.obj ({obj['triangles']} triangles,
// {obj['size'][0] * 100:.1f} x {obj['size'][1] * 100:.1f} x {obj['size'][2] * 100:.1f} cm).

world {{
  /// Where the object stands, x.
  param x ~ {priors[0]}
  /// Where the object stands, y.
  param y ~ {priors[1]}
  /// Its yaw about the vertical.
  param theta ~ {priors[2]}

  floor at 0 m
  /// The table, known: its top at {TABLE_TOP} m.
  box table {{ center [0, 0, {TABLE_TOP - 0.02} m]  size [1 m, 1 m, 4 cm] }}
  /// The object, resting on the table.
  mesh object {{ file "meshes/{name}.obj"  center [x, y, {TABLE_TOP} m]  yaw theta }}
}}

probe {{
  ball  5 mm
  noise 1 mm
  miss  0.01
  home  [0 m, 0 m, {top + 0.1:.3f} m]
}}

belief {{
  particles 2000
  seed      1
}}

root task Root {{
  children Top, Sides
  goal reach [x, y, {top:.3f} m]
}}

/// Touches down from above the region where the object may stand.
task Top {{
  localizes x, y
  actions 25 {{
    start grid([-{cm(span)}, -{cm(span)}, {top:.3f} m], [{cm(span)}, {cm(span)}, {top:.3f} m], [5, 5, 1])
    move down until contact within {cm(h + 0.08)}
  }}
  until std(x, y) < 5 mm or budget 6
}}

/// Horizontal touches at two heights, from a grid around the region toward the estimate (a start
/// the object may cover is offered only once the belief has moved away from it).
task Sides {{
  localizes x, y, theta
  actions 25 {{
    start grid([-{cm(ring)}, -{cm(ring)}, {z_low:.3f} m], [{cm(ring)}, {cm(ring)}, {z_low:.3f} m], [5, 5, 1])
    move toward estimate([x, y, {z_low:.3f} m]) until contact within {cm(1.5 * ring + 0.05)}
  }}
  actions 25 {{
    start grid([-{cm(ring)}, -{cm(ring)}, {z_high:.3f} m], [{cm(ring)}, {cm(ring)}, {z_high:.3f} m], [5, 5, 1])
    move toward estimate([x, y, {z_high:.3f} m]) until contact within {cm(1.5 * ring + 0.05)}
  }}
  until (std(x, y) < 1 mm and std(theta) < 1 deg) or budget 16
}}
"""


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    data = sys.argv[1]
    objects = []
    for name, urdf in NAMED:
        objects.append(convert(name, os.path.join(data, urdf)))
    for k in RANDOM:
        objects.append(convert(f"random_{k}", os.path.join(data, "random_urdfs", k, f"{k}.urdf")))
    for obj in objects:
        for level in ("local", "global"):
            with open(os.path.join(HERE, f"{obj['name']}_{level}.hier"), "w") as f:
                f.write(hierarchy(obj, level))
        print(f"{obj['name']:12s} {obj['urdf']:32s} {obj['original']:6d} -> {obj['triangles']:5d} triangles, "
              f"{obj['size'][0] * 100:5.1f} x {obj['size'][1] * 100:5.1f} x {obj['size'][2] * 100:5.1f} cm")


if __name__ == "__main__":
    main()
