#!/usr/bin/env python3
"""A plant of your own driven by ppfc.Controller: examples/drive_controller (C++) in Python.

The Panda follows its joint velocity command exactly (q += dt qd each control period); the
path is an S over 24 mm of a flat surface under the tool, planned on the surface as a camera
saw it, 1 mm nearer than it is, so that the layer-height controller must close that error
while the PPFC follows the path. The loop is the C++ example's, step for step, so both print
the same errors (ctest's python_test_controller compares them to 1e-9 mm).

    PYTHONPATH=build/python python3 examples/python/drive_controller.py \\
        assets/panda/panda_printhead.urdf

Exit 0 when, after the first second, the tool's distance to the path stays below
MAX_TRACKING_RMS_MM (rms) and the layer height's error below MAX_GAP_RMS_MM; 1 when not.
"""

import math
import sys

import numpy as np

import ppfc

LAYER_HEIGHT = 0.8e-3  # h_d, m (LayerHeightGains' default)
CALIBRATION_ERROR = 1e-3  # m: the surface lies this much farther along n
LENGTH, SPACING, WAVE = 24e-3, 0.5e-3, 3e-3  # the path, m
SETTLE = 1.0  # s before the errors count
MAX_TRACKING_RMS_MM = 0.266  # the paper's Table II, PPFC on its skin
MAX_GAP_RMS_MM = 0.05


def dot(a, b):
    """a . b summed in index order, as Eigen sums a 3-vector."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def plane_range(point, normal, origin, direction):
    """Distance along the unit ray (origin, direction) to the plane; None when it points away."""
    along = dot(normal, direction)
    if along < 1e-9:
        return None
    t = dot(normal, point - origin) / along
    return None if t < 0 else t


def unit_orthogonal(n):
    """A unit vector perpendicular to n, the one Eigen's unitOrthogonal() picks."""
    if abs(n[0]) > 1e-12 * abs(n[2]) or abs(n[1]) > 1e-12 * abs(n[2]):
        inv = 1.0 / math.sqrt(n[0] * n[0] + n[1] * n[1])
        return np.array([-n[1] * inv, n[0] * inv, 0.0])
    inv = 1.0 / math.sqrt(n[1] * n[1] + n[2] * n[2])
    return np.array([0.0, -n[2] * inv, n[1] * inv])


def cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def s_curve(start, n):
    """An S over LENGTH from start in the plane whose inward normal is n, as a ppfc.Path."""
    e1 = unit_orthogonal(n)
    e2 = cross(n, e1)
    count = int(LENGTH / SPACING) + 1
    points = np.empty((3, count))
    for k in range(count):
        s = k * SPACING
        points[:, k] = start + s * e1 + (WAVE * math.sin(2 * math.pi * s / LENGTH)) * e2
    return ppfc.Path(points, np.repeat(n.reshape(3, 1), count, axis=1))


def drive(controller, model, plane, q, max_steps):
    """The kinematic loop: measure, step, integrate the command, until the path is done."""
    dt = controller.config.ocp.dt
    path = controller.path
    inp, out = ppfc.ControlInput(model.dof), ppfc.ControlOutput(model.dof)
    inp.q = q
    e = dict(track_sq=0.0, track_max=0.0, gap_sq=0.0, samples=0, steps=0, unusable=0,
             completed=False)
    while e["steps"] < max_steps:
        kin = ppfc.forward_kinematics(model, inp.q)
        gap = plane_range(plane[0], plane[1], kin.p, kin.n)
        inp.reading = ppfc.SensorReading(0.0 if gap is None else gap, gap is not None)
        controller.update(inp, out)
        if out.status == ppfc.StepStatus.path_complete:
            e["completed"] = True
            break
        if out.status != ppfc.StepStatus.ok:
            e["unusable"] += 1
        if e["steps"] * dt >= SETTLE:
            # (10)-(11): the tool's distance to the path at Algorithm 1's segment
            offset = path.plane_offset(out.location.k, kin.p)
            d = math.sqrt(dot(offset, offset))
            h = gap - LAYER_HEIGHT if gap is not None else math.inf
            e["track_sq"] += d * d
            e["track_max"] = max(e["track_max"], d)
            e["gap_sq"] += h * h
            e["samples"] += 1
        inp.qd = out.qd_command
        inp.q = inp.q + dt * inp.qd
        e["steps"] += 1
    return e


def rms_mm(e, key):
    return 1e3 * math.sqrt(e[key] / max(e["samples"], 1))


def run(urdf):
    """The example's run: returns (tracking rms mm, tracking max mm, gap rms mm, errors)."""
    model = ppfc.RobotModel.from_urdf_file(urdf, "panda_link0", "panda_tool")
    # a comfortable pose with the tool pointing down, LAYER_HEIGHT over the path's start
    q = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
    kin = ppfc.forward_kinematics(model, q)
    start = kin.p + LAYER_HEIGHT * kin.n
    plane = (start + CALIBRATION_ERROR * kin.n, kin.n.copy())

    config = ppfc.ControllerConfig()  # Table I
    # no wall-clock cap on a solve: iterations, not this machine's load, decide the result
    config.solver.time_limit_s = math.inf
    controller = ppfc.PathFollowingController(model, s_curve(start, kin.n), config,
                                              ppfc.LayerHeightGains())
    seconds = controller.path.total_length() / config.ocp.gains.pd_dot
    e = drive(controller, model, plane, q, int(3 * seconds / config.ocp.dt))
    e["length_mm"] = 1e3 * controller.path.total_length()
    return rms_mm(e, "track_sq"), 1e3 * e["track_max"], rms_mm(e, "gap_sq"), e, seconds


def main(argv):
    if len(argv) != 2:
        print("usage: drive_controller.py PANDA_URDF", file=sys.stderr)
        return 2
    track, track_max, gap, e, seconds = run(argv[1])
    dt = ppfc.OcpConfig().dt
    print("path of %.1f mm: %s after %d steps (%.2f s; %.2f s at pd_dot), %d not ok" % (
        e["length_mm"], "completed" if e["completed"] else "NOT completed", e["steps"],
        e["steps"] * dt, seconds, e["unusable"]))
    print("tracking error after %.0f s: rms %.4f mm, max %.4f mm (bound: rms < %.3f mm)" % (
        SETTLE, track, track_max, MAX_TRACKING_RMS_MM))
    print("layer height error after %.0f s: rms %.4f mm (bound: < %.3f mm)" % (
        SETTLE, gap, MAX_GAP_RMS_MM))
    print("exact: tracking rms %.17g mm, max %.17g mm, layer height rms %.17g mm, %d steps" % (
        track, track_max, gap, e["steps"]))
    ok = e["completed"] and track < MAX_TRACKING_RMS_MM and gap < MAX_GAP_RMS_MM
    print("ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
