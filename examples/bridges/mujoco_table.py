#!/usr/bin/env python3
"""A seqasub bridge to a real physics engine: MuJoCo (the `mujoco` package on PyPI).

The world is a table box of a given size and pose on a floor plane; the probe is a ball on three
slide joints, driven kinematically along each requested motion. Contact comes from MuJoCo's own
collision detection and constraint solver (`mj_forward`, `data.contact`, `mj_contactForce`),
never from seqasub's geometry:

- `contact`: the ball moves along the motion until MuJoCo reports a contact between it and a
  solid; the distance is found to 0.01 mm by bisection, and reported with Gaussian noise.
- `release`: the ball is pressed `--press` metres into the surface it stands on (its centre that
  much below `start` along the surface's normal) and slides; the guard fires where MuJoCo reports
  no contact with that surface any more, or where a contact opposes the motion (`blocked`).

It speaks protocol version 2 (docs/protocol.md): the handshake announces the probe and the
capabilities, a motion whose start, waypoints or farthest point leave `--workspace` gets an
`infeasible` reply, and observations carry `outcome`, `contact_point`, `normal` and `force`.
Step k's noise depends only on `--seed` and k, so a resumed run meets the same noise.

    seqasub run hierarchies/peg_in_hole_sensor.hier --backend process \\
      --cmd "python3 examples/bridges/mujoco_table.py --table 0.01,-0.02,0.72,0.85,1.15"

(`peg_in_hole.hier`, whose ball does not press, needs `--allow-probe-mismatch` against this
bridge's 2 mm press, or `--press 0` here.)

Only the standard library, numpy and mujoco are used. Logging goes to stderr.
"""

import argparse
import json
import math
import sys

import mujoco
import numpy as np

PROTOCOL = 2
# The coarse step along a motion (m) and the bisection's final resolution (m).
COARSE = 0.002
FINE = 1e-5


def log(*parts):
    print("[mujoco_table]", *parts, file=sys.stderr, flush=True)


def numbers(text, count, flag):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise SystemExit(f"error: {flag} needs numbers separated by commas, got {text!r}")
    if len(values) not in count:
        raise SystemExit(f"error: {flag} needs {' or '.join(str(c) for c in count)} numbers, got {text!r}")
    return values


class World:
    def __init__(self, args):
        table = numbers(args.table, (5, 6), "--table")
        x, y, z, w, l = table[:5]
        yaw = math.radians(table[5]) if len(table) == 6 else 0.0
        t = args.thickness
        if w <= 0 or l <= 0 or t <= 0 or args.radius <= 0:
            raise SystemExit("error: the table's sizes and the ball's radius must be positive")
        if not 0 <= args.press < args.radius:
            raise SystemExit(f"error: --press {args.press} must be in [0, the radius {args.radius})")
        quat = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        xml = f"""
<mujoco model="seqasub-table">
  <option gravity="0 0 0"/>
  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.1" pos="0 0 0"/>
    <geom name="table" type="box" size="{w / 2} {l / 2} {t / 2}" pos="{x} {y} {z - t / 2}"
          quat="{quat[0]} {quat[1]} {quat[2]} {quat[3]}"/>
    <body name="probe">
      <joint name="px" type="slide" axis="1 0 0" limited="false"/>
      <joint name="py" type="slide" axis="0 1 0" limited="false"/>
      <joint name="pz" type="slide" axis="0 0 1" limited="false"/>
      <geom name="ball" type="sphere" size="{args.radius}" mass="0.05"/>
    </body>
  </worldbody>
</mujoco>"""
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.ball = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, "ball")
        self.radius = args.radius
        self.press = args.press

    def contacts(self, centre):
        """MuJoCo's contacts of the ball with its centre at `centre`: (geom, point, normal out of
        the solid towards the ball, normal force)."""
        d = self.data
        d.qpos[:] = centre
        d.qvel[:] = 0.0
        mujoco.mj_forward(self.model, d)
        found = []
        force = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            if self.ball not in (c.geom1, c.geom2):
                continue
            other = c.geom2 if c.geom1 == self.ball else c.geom1
            # The frame's first axis points from geom1 to geom2.
            normal = np.array(c.frame[:3])
            if c.geom1 != self.ball:
                normal = -normal
            normal = -normal  # now from the solid towards the ball
            mujoco.mj_contactForce(self.model, d, i, force)
            found.append((other, np.array(c.pos), normal, abs(float(force[0]))))
        return found


def bisect(touching, lo, hi):
    """The smallest distance in (lo, hi] where `touching` holds, given it fails at lo, holds at hi."""
    while hi - lo > FINE:
        mid = 0.5 * (lo + hi)
        if touching(mid):
            hi = mid
        else:
            lo = mid
    return hi


def guarded(world, motion):
    start = np.array(motion["start"], dtype=float)
    direction = np.array(motion["direction"], dtype=float)
    direction /= np.linalg.norm(direction)
    length = float(motion["max_length"])
    point = lambda s, base=start: base + s * direction
    steps = max(1, int(math.ceil(length / COARSE)))
    grid = [min(length, k * COARSE) for k in range(steps + 1)]
    if motion["guard"] == "contact":
        touching = lambda s: bool(world.contacts(point(s)))
        if touching(0.0):
            return dict(fired=True, distance=0.0, stop=0.0, outcome="contact", at=point(0.0))
        for a, b in zip(grid, grid[1:]):
            if touching(b):
                s = bisect(touching, a, b)
                return dict(fired=True, distance=s, stop=s, outcome="contact", at=point(s))
        return dict(fired=False, stop=length, outcome="none", at=point(length))
    # Release: stand on the surface below the start, pressed into it, and slide.
    here = world.contacts(start - np.array([0.0, 0.0, world.radius * 0.5]))
    support = None
    for geom, _, normal, _ in world.contacts(start) or here:
        support = (geom, normal)
        break
    if support is None:
        # Nothing under the ball at the start: the support is lost at once.
        return dict(fired=True, distance=0.0, stop=0.0, outcome="released", at=start)
    geom, normal = support
    pressed = start - world.press * normal

    def state(s):
        on, blocked = False, False
        for g, _, n, _ in world.contacts(point(s, pressed)):
            if g == geom:
                on = True
            elif float(np.dot(n, direction)) < -0.5:
                blocked = True
        return on, blocked

    for a, b in zip(grid, grid[1:]):
        on, blocked = state(b)
        if blocked:
            s = bisect(lambda s: state(s)[1], a, b)
            return dict(fired=True, distance=s, stop=s, outcome="blocked", at=point(s, pressed))
        if not on:
            s = bisect(lambda s: not state(s)[0], a, b)
            return dict(fired=True, distance=s, stop=s, outcome="released", at=point(s, pressed))
    return dict(fired=False, stop=length, outcome="none", at=point(length, pressed))


def inside(box, p):
    return all(box[2 * k] <= p[k] <= box[2 * k + 1] for k in range(3))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--table", default="0,0,0.7,0.8,1.2",
                        help="centre x, centre y, top height, width (x), length (y)[, yaw in degrees]")
    parser.add_argument("--thickness", type=float, default=0.04, help="thickness of the table top (m)")
    parser.add_argument("--radius", type=float, default=0.01, help="the ball's radius (m)")
    parser.add_argument("--press", type=float, default=0.002,
                        help="how far the ball is pressed into a surface it slides on (m)")
    parser.add_argument("--noise", type=float, default=0.002, help="std of the reported distance (m)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise (step k's noise: seed and k)")
    parser.add_argument("--workspace", default="-2,2,-2,2,0,2",
                        help="xmin,xmax,ymin,ymax,zmin,zmax: motions starting or passing outside are infeasible")
    args = parser.parse_args()
    world = World(args)
    box = numbers(args.workspace, (6,), "--workspace")
    out = sys.stdout

    def say(message):
        out.write(json.dumps(message) + "\n")
        out.flush()

    for line in sys.stdin:
        try:
            request = json.loads(line)
        except json.JSONDecodeError as e:
            say({"type": "error", "message": f"not JSON: {e}"})
            continue
        kind = request.get("type")
        if kind == "hello":
            versions = request.get("versions") or [request.get("protocol", 1)]
            chosen = PROTOCOL if PROTOCOL in versions else max(v for v in versions if v <= PROTOCOL)
            probe = request.get("probe") or {}
            if probe and abs(probe.get("radius", args.radius) - args.radius) > 5e-4:
                log(f"the hierarchy's ball is {probe.get('radius')} m, this robot's {args.radius} m")
            say({"type": "hello", "protocol": chosen, "bridge": f"mujoco_table (MuJoCo {mujoco.__version__})",
                 "capabilities": ["contact", "release"],
                 "probe": {"radius": args.radius, "press": args.press}})
        elif kind == "execute":
            ident, step = request["id"], request["step"]
            motion, transfer = request["motion"], request["transfer"]
            start = np.array(motion["start"], dtype=float)
            far = start + float(motion["max_length"]) * np.array(motion["direction"], dtype=float)
            path = [transfer["from"], *transfer.get("via", []), motion["start"]]
            outside = [p for p in path if not inside(box, p)]
            # The motion's far end may leave the workspace only downwards onto the floor.
            if outside or not inside(box, [far[0], far[1], max(far[2], box[4])]):
                where = outside[0] if outside else far.tolist()
                say({"type": "infeasible", "id": ident,
                     "reason": f"{[round(v, 3) for v in where]} is outside the workspace {box}"})
                continue
            result = guarded(world, motion)
            rng = np.random.default_rng([args.seed, step])
            reply = {"type": "observation", "id": ident, "fired": result["fired"],
                     "end": [float(v) for v in result["at"]], "outcome": result["outcome"]}
            if result["fired"]:
                noisy = result["distance"] + args.noise * float(rng.standard_normal())
                reply["distance"] = min(max(noisy, 0.0), float(motion["max_length"]))
                if result["outcome"] != "released":
                    contacts = world.contacts(result["at"])
                    if contacts:
                        _, pos, normal, force = contacts[0]
                        reply["contact_point"] = [float(v) for v in pos]
                        reply["normal"] = [float(v) for v in normal / np.linalg.norm(normal)]
                        reply["force"] = force
                if result["outcome"] == "blocked":
                    reply["blocked"] = True
            say(reply)
        elif kind == "goal":
            target = request["target"]
            if not inside(box, target):
                say({"type": "infeasible", "id": request["id"], "reason": f"the goal {target} is outside the workspace"})
            else:
                say({"type": "reached", "id": request["id"], "reached": target})
        elif kind == "shutdown":
            return
        else:
            say({"type": "error", "id": request.get("id"), "message": f"unknown request {kind!r}"})


if __name__ == "__main__":
    main()
