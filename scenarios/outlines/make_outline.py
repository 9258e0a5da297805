#!/usr/bin/env python3
"""Writes u_notch.csv: a U-shaped print region (12 mm x 12 mm, a 4 mm notch
from the top down to y = -2 mm) in the skin frame's x-y plane, millimetres,
its corners rounded as a hand-drawn outline's are (1.5 mm outside, 1 mm in
the notch), a point about every 15 degrees of each arc. The notch splits the
zigzag's lines: the region prints as more than one piece.

    scenarios/outlines/make_outline.py > scenarios/outlines/u_notch.csv
"""
import math

CORNERS = [(-6, -6), (6, -6), (6, 6), (2, 6), (2, -2), (-2, -2), (-2, 6), (-6, 6)]  # counter-clockwise
OUTSIDE, NOTCH = 1.5, 1.0  # fillet radii, mm


def fillet(prev, corner, nxt, radius):
    """The arc tangent to both edges at a corner, from the incoming edge to the outgoing one."""
    din = [corner[i] - prev[i] for i in (0, 1)]
    dout = [nxt[i] - corner[i] for i in (0, 1)]
    lin, lout = math.hypot(*din), math.hypot(*dout)
    din, dout = [v / lin for v in din], [v / lout for v in dout]
    turn = math.atan2(din[0] * dout[1] - din[1] * dout[0], din[0] * dout[0] + din[1] * dout[1])
    cut = radius * math.tan(abs(turn) / 2)
    start = [corner[i] - cut * din[i] for i in (0, 1)]
    side = 1 if turn > 0 else -1  # the centre on the turn's side
    centre = [start[0] - side * radius * din[1], start[1] + side * radius * din[0]]
    steps = max(2, round(abs(turn) / math.radians(15)))
    a0 = math.atan2(start[1] - centre[1], start[0] - centre[0])
    return [(centre[0] + radius * math.cos(a0 + turn * k / steps),
             centre[1] + radius * math.sin(a0 + turn * k / steps)) for k in range(steps + 1)]


print("# a U-shaped region for scenarios/outline.yaml (skin frame, mm); made by make_outline.py")
print("x_mm,y_mm")
n = len(CORNERS)
for k in range(n):
    prev, corner, nxt = CORNERS[k - 1], CORNERS[k], CORNERS[(k + 1) % n]
    convex = (corner[0] - prev[0]) * (nxt[1] - corner[1]) - (corner[1] - prev[1]) * (nxt[0] - corner[0]) > 0
    for x, y in fillet(prev, corner, nxt, OUTSIDE if convex else NOTCH):
        print(f"{x:.3f},{y:.3f}")
