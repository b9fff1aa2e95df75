"""A backend written in Python: a simulated table whose contact sensor reports 1 cm late.

`seqasub.run(tree, backend=obj)` hands `obj.execute` the protocol's `execute` message as a dict
and reads its `observation` back (docs/protocol.md); `obj.reach` gets the `goal` message. The
same object could drive a real arm through rclpy or a simulator like PyBullet.

    pip install ./python
    python examples/python/table_backend.py
"""

import random

import seqasub


class OffsetTable:
    """A table (centre x, y, top height z, width w, length l) touched by a 1 cm ball; every
    contact fires `offset` metres late, a bias no world of the hierarchy explains."""

    def __init__(self, x, y, z, w, l, offset=0.01, seed=0):
        self.x, self.y, self.z, self.w, self.l, self.offset = x, y, z, w, l, offset
        self.rng = random.Random(seed)

    def execute(self, request):
        m = request["motion"]
        start, d, length = m["start"], m["direction"], m["max_length"]
        if m["guard"] == "contact":
            inside = abs(start[0] - self.x) <= self.w / 2 and abs(start[1] - self.y) <= self.l / 2
            distance = start[2] - (self.z + 0.01) + self.offset if inside else None
        else:
            exits = [
                (side - start[k]) / d[k]
                for k, (c, half) in enumerate(((self.x, self.w / 2), (self.y, self.l / 2)))
                if abs(d[k]) > 1e-12
                for side in (c - half, c + half)
                if (side - start[k]) / d[k] > 0
            ]
            distance = min(exits) if exits else None
        if distance is None or distance > length:
            end = [start[i] + d[i] * length for i in range(3)]
            return {"type": "observation", "id": request["id"], "fired": False, "end": end}
        end = [start[i] + d[i] * distance for i in range(3)]
        noisy = min(max(distance + self.rng.gauss(0.0, 0.002), 0.0), length)
        return {"type": "observation", "id": request["id"], "fired": True, "distance": noisy, "end": end}

    def reach(self, request):
        return {"type": "reached", "id": request["id"], "reached": request["target"]}


if __name__ == "__main__":
    tree = seqasub.load("hierarchies/peg_in_hole.hier")
    report = seqasub.run(tree, backend=OffsetTable(0.03, -0.04, 0.72, 0.85, 1.15), seed=1)
    for name, estimate in sorted(report["posterior"].items()):
        print(f"{name} = {estimate['mean']:.4f} +- {estimate['std']:.4f}")
    # The late contact puts the table 1 cm low: z is about 0.71, with a 2 mm std. One touch
    # cannot tell a bias from a lower table, so the run may still call itself consistent.
    print("consistent:", report["consistent"], "warnings:", report["warnings"])
