#!/usr/bin/env python3
"""A seqasub bridge to an arm in MuJoCo (the `mujoco` package on PyPI): a ball tool on three joints.

The robot is a base on a pedestal with three hinge joints (a vertical yaw axis, a shoulder and an
elbow), an upper arm and a forearm, and a ball at the forearm's end. Each joint has limits and a
position servo (`<position>` actuators with stiffness and damping); gravity acts and the arm's
bodies are gravity-compensated, as a real arm's controller does. The bridge never places the ball:
it commands joint angles, from a closed-form inverse kinematics of points along the requested
path, and MuJoCo integrates the arm's dynamics (`mj_step`). Everything the bridge reports is what
the simulated arm did: where the ball is comes from the joints (forward kinematics), contacts and
forces from MuJoCo's collision detection and contact solver.

- Before moving, the whole path is checked: the transfer (through its waypoints) and the motion
  to its `max_length`, every 5 mm. A point the arm cannot reach (out of reach, too close to the
  yaw axis) or reach only past a joint's limit, or outside `--workspace`, is refused with an
  `infeasible` reply naming the point and why; the arm has not moved, so the reply has no `at`.
- The transfer is flown at `--transfer-speed` through the waypoints. If the ball meets anything
  on the way harder than `--collision-force` (but the surface it leaves, and in the last 2 cm,
  where the start may lie on a surface: there it stops once it presses as hard as a touch), the
  arm stops, a protective stop, and the bridge answers with an `error` naming the step and the point:
  on a robot that is a collision.
- `contact`: the ball moves along the motion at the requested speed until the normal force on it
  exceeds `--threshold`; the distance is where the ball's centre then is, measured along the
  motion from the start, plus Gaussian noise.
- `release`: the servos press the ball `--press` into the surface under the start (they command
  the path that much below it), then slide; the guard fires when MuJoCo reports no contact with
  that surface any more, or a contact that opposes the motion (`blocked`); then the servos stop
  pressing (the ball backs up by the press and 1 mm, where the reply's `end` is). How deep the ball
  really presses depends on the servos and the contact's softness: a calibration measures it
  (docs/calibration.md).

Only the ball collides; the links do not (they are drawn but pass through solids). The contact
is frictionless (`condim 1`, a ball-transfer tip): with friction, MuJoCo's contact under these
stiff servos chatters, and a slide loses its surface again and again before the edge. Protocol
version 2 (docs/protocol.md). Step k's noise depends only on `--seed` and k.

    seqasub run hierarchies/calibrate_release.hier --backend process \\
      --cmd "python3 examples/bridges/mujoco_arm.py --table 0,0,0.75,0.4,0.3 --thickness 0.02"

Logging goes to stderr (`--verbose` for every motion).
"""

import argparse
import json
import math
import os
import sys

import mujoco
import numpy as np

# The table bridge beside this file: its parsing of comma-separated flags and workspace test.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mujoco_table import inside, numbers  # noqa: E402

PROTOCOL = 2
# How finely a path is checked for reach and joint limits before the arm moves (m).
CHECK_STEP = 0.005
# The last stretch of a transfer, where it may land on a surface (m): twice seqasub's default
# clearance, where its planner, too, holds the path only to run into nothing.
LANDING = 0.02


def log(*parts):
    print("[mujoco_arm]", *parts, file=sys.stderr, flush=True)


class Unreachable(Exception):
    """A point the arm cannot reach, or only past a joint's limit."""


class Collision(Exception):
    """The ball met something during a transfer: a protective stop."""


class Arm:
    def __init__(self, args):
        table = numbers(args.table, (5, 6), "--table")
        x, y, z, w, l = table[:5]
        yaw = math.radians(table[5]) if len(table) == 6 else 0.0
        t = args.thickness
        if w <= 0 or l <= 0 or t <= 0 or args.radius <= 0:
            raise SystemExit("error: the table's sizes and the ball's radius must be positive")
        if not 0 <= args.press < args.radius:
            raise SystemExit(f"error: --press {args.press} must be in [0, the radius {args.radius})")
        self.base = np.array(numbers(args.base, (3,), "--base"))
        self.l1, self.l2 = numbers(args.links, (2,), "--links")
        if self.l1 <= 0 or self.l2 <= 0:
            raise SystemExit("error: --links must be positive")
        # Joint limits (rad): the yaw about the base's forward direction (+x), the shoulder's
        # elevation of the upper arm, the elbow's bend (negative: the elbow above the line from
        # the shoulder to the ball).
        self.limits = [
            (math.radians(-120), math.radians(120)),
            (math.radians(-60), math.radians(120)),
            (math.radians(-170), math.radians(-5)),
        ]
        self.radius = args.radius
        self.press = args.press
        self.threshold = args.threshold
        self.collision = args.collision_force
        self.dt = args.timestep
        quat = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        lim = [f"{lo} {hi}" for lo, hi in self.limits]
        kp, kv = args.kp, args.kv
        xml = f"""
<mujoco model="seqasub-arm">
  <compiler angle="radian"/>
  <option timestep="{self.dt}" gravity="0 0 -9.81" integrator="implicitfast"/>
  <default>
    <joint damping="0.5" armature="0.05" limited="true"/>
    <geom condim="1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="20 20 0.1" pos="0 0 0"/>
    <geom name="table" type="box" size="{w / 2} {l / 2} {t / 2}" pos="{x} {y} {z - t / 2}"
          quat="{quat[0]} {quat[1]} {quat[2]} {quat[3]}"/>
    <geom name="pedestal" type="cylinder" size="0.06 {self.base[2] / 2}"
          pos="{self.base[0]} {self.base[1]} {self.base[2] / 2}" contype="0" conaffinity="0"/>
    <body name="turret" pos="{self.base[0]} {self.base[1]} {self.base[2]}" gravcomp="1">
      <joint name="yaw" type="hinge" axis="0 0 1" range="{lim[0]}"/>
      <geom type="cylinder" size="0.05 0.04" mass="3" contype="0" conaffinity="0"/>
      <body name="upper" gravcomp="1">
        <joint name="shoulder" type="hinge" axis="0 -1 0" range="{lim[1]}"/>
        <geom type="capsule" fromto="0 0 0 {self.l1} 0 0" size="0.035" mass="2.5" contype="0" conaffinity="0"/>
        <body name="fore" pos="{self.l1} 0 0" gravcomp="1">
          <joint name="elbow" type="hinge" axis="0 -1 0" range="{lim[2]}"/>
          <geom type="capsule" fromto="0 0 0 {self.l2 - args.radius} 0 0" size="0.025" mass="1.5"
                contype="0" conaffinity="0"/>
          <geom name="ball" type="sphere" pos="{self.l2} 0 0" size="{args.radius}" mass="0.1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position joint="yaw" kp="{kp}" kv="{kv}"/>
    <position joint="shoulder" kp="{kp}" kv="{kv}"/>
    <position joint="elbow" kp="{kp}" kv="{kv}"/>
  </actuator>
</mujoco>"""
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        self.ball = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, "ball")
        self.names = {i: mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, i) or f"geom {i}"
                      for i in range(self.model.ngeom)}
        rest = numbers(args.rest, (3,), "--rest")
        try:
            q = self.ik(rest)
        except Unreachable as e:
            raise SystemExit(f"error: --rest {args.rest}: {e}")
        self.data.qpos[:] = q
        self.data.ctrl[:] = q
        mujoco.mj_forward(self.model, self.data)
        self.steps = 0

    # -- kinematics -------------------------------------------------------------------------

    def ik(self, p):
        """The joint angles that put the ball's centre at `p` (elbow up), or `Unreachable`."""
        d = np.asarray(p, dtype=float) - self.base
        r = math.hypot(d[0], d[1])
        if r < 0.05:
            raise Unreachable("within 5 cm of the yaw axis")
        h = d[2]
        cos_elbow = (r * r + h * h - self.l1 ** 2 - self.l2 ** 2) / (2 * self.l1 * self.l2)
        if cos_elbow > 1.0:
            raise Unreachable(f"out of reach ({math.hypot(r, h):.3f} m from the shoulder, "
                              f"the arm's reach {self.l1 + self.l2:.3f} m)")
        if cos_elbow < -1.0:
            raise Unreachable("too close to the shoulder")
        elbow = -math.acos(cos_elbow)
        shoulder = math.atan2(h, r) - math.atan2(self.l2 * math.sin(elbow), self.l1 + self.l2 * math.cos(elbow))
        q = [math.atan2(d[1], d[0]), shoulder, elbow]
        for name, value, (lo, hi) in zip(("yaw", "shoulder", "elbow"), q, self.limits):
            if not lo <= value <= hi:
                raise Unreachable(f"the {name} joint would be at {math.degrees(value):.1f} deg, "
                                  f"outside its limits [{math.degrees(lo):.0f}, {math.degrees(hi):.0f}] deg")
        return q

    def ball_at(self):
        return np.array(self.data.geom_xpos[self.ball])

    def check(self, points):
        """Every segment between consecutive points, sampled every CHECK_STEP: reachable?"""
        for a, b in zip(points, points[1:]):
            a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
            n = max(1, int(math.ceil(np.linalg.norm(b - a) / CHECK_STEP)))
            for k in range(n + 1):
                p = a + (b - a) * (k / n)
                try:
                    self.ik(p)
                except Unreachable as e:
                    raise Unreachable(f"{[round(float(v), 3) for v in p]}: {e}")

    # -- dynamics ---------------------------------------------------------------------------

    def contacts(self):
        """MuJoCo's contacts of the ball now: (geom, point, normal out of the solid, normal force)."""
        d = self.data
        found = []
        force = np.zeros(6)
        for i in range(d.ncon):
            c = d.contact[i]
            if self.ball not in (c.geom1, c.geom2):
                continue
            other = c.geom2 if c.geom1 == self.ball else c.geom1
            # The contact frame's first axis is the normal, pointing from geom1 to geom2.
            normal = np.array(c.frame[:3])
            if c.geom2 == self.ball:
                normal = normal  # from the solid (geom1) towards the ball (geom2)
            else:
                normal = -normal
            mujoco.mj_contactForce(self.model, d, i, force)
            found.append((other, np.array(c.pos), normal, abs(float(force[0]))))
        return found

    def step_to(self, p):
        """Command the joints towards the ball at `p` for one time step."""
        self.data.ctrl[:] = self.ik(p)
        mujoco.mj_step(self.model, self.data)
        self.steps += 1

    def settle(self, p, most=400):
        """Hold the command at `p` until the arm is still (or `most` steps)."""
        for _ in range(most):
            self.step_to(p)
            if float(np.max(np.abs(self.data.qvel))) < 1e-3:
                break

    def fly(self, points, speed, what):
        """The transfer: through `points` at `speed`. A contact on the way is a collision, but
        with the surface the ball leaves, and in the last LANDING of the path (a start that lies
        on a surface, where the ball stops once it presses as hard as a touch would)."""
        leaving = {g for g, _, _, _ in self.contacts()}
        legs = [(np.asarray(a, dtype=float), np.asarray(b, dtype=float)) for a, b in zip(points, points[1:])]
        remaining = sum(float(np.linalg.norm(b - a)) for a, b in legs)
        for a, b in legs:
            length = float(np.linalg.norm(b - a))
            n = max(1, int(math.ceil(length / (speed * self.dt))))
            for k in range(1, n + 1):
                self.step_to(a + (b - a) * (k / n))
                touching = self.contacts()
                now = {g for g, _, _, _ in touching}
                leaving &= now
                left = remaining - length * (k / n)
                if left <= LANDING:
                    if sum(f for _, _, _, f in touching) > self.threshold:
                        self.settle(self.ball_at(), most=50)
                        return
                    continue
                for g, pos, _, force in touching:
                    if g not in leaving and force > self.collision:
                        raise Collision(f"{what}: the ball ran into {self.names[g]} at "
                                        f"{[round(float(v), 4) for v in pos]} during the transfer "
                                        f"({force:.1f} N): a protective stop")
            remaining -= length
        self.settle(points[-1])

    def guarded(self, motion):
        start = np.array(motion["start"], dtype=float)
        direction = np.array(motion["direction"], dtype=float)
        direction /= np.linalg.norm(direction)
        length = float(motion["max_length"])
        speed = float(motion.get("speed") or 0.05)
        ds = speed * self.dt
        along = lambda: float(np.dot(self.ball_at() - start, direction))
        if motion["guard"] == "contact":
            s = 0.0
            while s < length:
                s = min(length, s + ds)
                self.step_to(start + s * direction)
                touching = self.contacts()
                force = sum(f for _, _, _, f in touching)
                if force > self.threshold:
                    here = self.ball_at()
                    self.settle(here, most=50)
                    g, pos, normal, _ = max(touching, key=lambda c: c[3])
                    return dict(fired=True, distance=along(), outcome="contact", point=pos,
                                normal=normal, force=force)
            self.settle(start + length * direction, most=50)
            return dict(fired=False, outcome="none")
        # Release: press into the surface under the start, then slide.
        under = [c for c in self.contacts()]
        if not under:
            # Not resting on anything: reach down a little (at most the radius) to find it.
            s = 0.0
            while s < self.radius and not under:
                s += ds
                self.step_to(start - np.array([0.0, 0.0, s]))
                under = self.contacts()
        if not under:
            return dict(fired=True, distance=0.0, outcome="released", point=None, normal=None, force=0.0)
        support, _, normal, _ = max(under, key=lambda c: c[3])
        pressed = start - self.press * normal
        here = self.ball_at()
        n = max(1, int(math.ceil(np.linalg.norm(pressed - here) / ds)))
        for k in range(1, n + 1):
            self.step_to(here + (pressed - here) * (k / n))
        self.settle(pressed, most=100)
        s = 0.0
        while s < length:
            s = min(length, s + ds)
            self.step_to(pressed + s * direction)
            on, blocked = False, None
            for g, pos, nrm, force in self.contacts():
                if g == support:
                    on = True
                elif float(np.dot(nrm, direction)) < -0.5:
                    blocked = (pos, nrm, force)
            if blocked is not None:
                distance = along()
                self.unpress(normal)
                return dict(fired=True, distance=distance, outcome="blocked", point=blocked[0],
                            normal=blocked[1], force=blocked[2])
            if not on:
                distance = along()
                self.unpress(normal)
                return dict(fired=True, distance=distance, outcome="released", point=None, normal=None,
                            force=0.0)
        self.unpress(normal)
        return dict(fired=False, outcome="none")

    def unpress(self, normal):
        """After a slide: stop pressing, back up along the surface's normal by the press and 1 mm
        (the slide's start had the touch's own press in it), clear of the surface."""
        here = self.ball_at()
        up = here + (self.press + 0.001) * normal
        n = max(1, int(math.ceil((self.press + 0.001) / (0.02 * self.dt))))
        for k in range(1, n + 1):
            self.step_to(here + (up - here) * (k / n))
        self.settle(up, most=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--table", default="0,0,0.75,0.4,0.3",
                        help="centre x, centre y, top height, width (x), length (y)[, yaw in degrees]")
    parser.add_argument("--thickness", type=float, default=0.02, help="thickness of the table top (m)")
    parser.add_argument("--radius", type=float, default=0.01, help="the ball's radius (m)")
    parser.add_argument("--press", type=float, default=0.002,
                        help="how far the servos press the ball into a surface it slides on (m)")
    parser.add_argument("--threshold", type=float, default=1.0,
                        help="the normal force (N) at which a contact motion's guard fires")
    parser.add_argument("--collision-force", type=float, default=2.0,
                        help="a contact above this force (N) during a transfer is a collision")
    parser.add_argument("--noise", type=float, default=0.002, help="std of the reported distance (m)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the noise (step k's noise: seed and k)")
    parser.add_argument("--base", default="-0.55,0,0.95",
                        help="x,y,z of the shoulder (the yaw axis is vertical through x,y)")
    parser.add_argument("--links", default="0.55,0.55", help="lengths of the upper arm and the forearm (m)")
    parser.add_argument("--rest", default="-0.1,0,1.05", help="where the ball is when the bridge starts")
    parser.add_argument("--kp", type=float, default=20000.0, help="the joint servos' stiffness (N m / rad)")
    parser.add_argument("--kv", type=float, default=800.0, help="the joint servos' damping (N m s / rad)")
    parser.add_argument("--timestep", type=float, default=0.001, help="MuJoCo's time step (s)")
    parser.add_argument("--transfer-speed", type=float, default=0.25, help="speed of transfers (m/s)")
    parser.add_argument("--force-limit", type=float, default=None,
                        help="announce a protective stop above this contact force (N)")
    parser.add_argument("--workspace", default="-2,2,-2,2,0,2",
                        help="xmin,xmax,ymin,ymax,zmin,zmax: motions starting or passing outside are infeasible")
    parser.add_argument("--verbose", action="store_true", help="log every motion on stderr")
    args = parser.parse_args()
    arm = Arm(args)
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
            answer = {"type": "hello", "protocol": chosen,
                      "bridge": f"mujoco_arm (MuJoCo {mujoco.__version__}, 3 joints)",
                      "capabilities": ["contact", "release"],
                      "probe": {"radius": args.radius, "press": args.press},
                      "at": [float(v) for v in arm.ball_at()]}
            if args.force_limit is not None:
                answer["force_limit"] = args.force_limit
            say(answer)
        elif kind == "execute":
            ident, step = request["id"], request["step"]
            motion, transfer = request["motion"], request["transfer"]
            start = np.array(motion["start"], dtype=float)
            far = start + float(motion["max_length"]) * np.array(motion["direction"], dtype=float)
            here = [float(v) for v in arm.ball_at()]
            path = [here, *transfer.get("via", []), motion["start"]]
            outside = [p for p in path if not inside(box, p)]
            try:
                if outside or not inside(box, [far[0], far[1], max(far[2], box[4])]):
                    where = outside[0] if outside else far.tolist()
                    raise Unreachable(f"{[round(v, 3) for v in where]} is outside the workspace {box}")
                arm.check(path)
                arm.check([start, far])
            except Unreachable as e:
                if args.verbose:
                    log(f"step {step}: infeasible: {e}")
                say({"type": "infeasible", "id": ident, "reason": f"no joint solution: {e}"})
                continue
            try:
                arm.fly(path, args.transfer_speed, f"step {step}")
            except Collision as e:
                log(str(e))
                say({"type": "error", "id": ident, "message": str(e)})
                continue
            result = arm.guarded(motion)
            rng = np.random.default_rng([args.seed, step])
            reply = {"type": "observation", "id": ident, "fired": result["fired"],
                     "end": [float(v) for v in arm.ball_at()], "outcome": result["outcome"]}
            if result["fired"]:
                noisy = result["distance"] + args.noise * float(rng.standard_normal())
                reply["distance"] = min(max(noisy, 0.0), float(motion["max_length"]))
                if result["point"] is not None:
                    reply["contact_point"] = [float(v) for v in result["point"]]
                    reply["normal"] = [float(v) for v in result["normal"] / np.linalg.norm(result["normal"])]
                reply["force"] = float(result["force"])
                if result["outcome"] == "blocked":
                    reply["blocked"] = True
            if args.verbose:
                log(f"step {step}: {motion['guard']} {result['outcome']} at {reply.get('distance')}")
            say(reply)
        elif kind == "goal":
            target = [float(v) for v in request["target"]]
            here = [float(v) for v in arm.ball_at()]
            # Up 5 cm, across, and down onto the goal (which a ball cannot reach on a surface: it
            # stops where it presses as hard as a touch would).
            high = max(here[2], target[2]) + 0.05
            path = [here, [here[0], here[1], high], [target[0], target[1], high], target]
            try:
                if not inside(box, target):
                    raise Unreachable(f"the goal {target} is outside the workspace")
                arm.check(path)
            except Unreachable as e:
                say({"type": "infeasible", "id": request["id"], "reason": f"no joint solution: {e}"})
                continue
            try:
                arm.fly(path, args.transfer_speed, "the goal")
            except Collision as e:
                log(str(e))
                say({"type": "error", "id": request["id"], "message": str(e)})
                continue
            say({"type": "reached", "id": request["id"], "reached": [float(v) for v in arm.ball_at()]})
        elif kind == "shutdown":
            return
        else:
            say({"type": "error", "id": request.get("id"), "message": f"unknown request {kind!r}"})


if __name__ == "__main__":
    main()
