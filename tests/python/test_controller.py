"""ppfc.Controller from Python: the C++ example's loop in Python gives the C++ example's
numbers; the kinematics are the run's; sizes are checked at the edge."""

import importlib.util
import math
import os
import re
import subprocess

import numpy as np
import pytest

import ppfc
from conftest import SOURCE, scenario

URDF = os.path.join(SOURCE, "assets", "panda", "panda_printhead.urdf")


def example():
    """examples/python/drive_controller.py as a module."""
    file = os.path.join(SOURCE, "examples", "python", "drive_controller.py")
    spec = importlib.util.spec_from_file_location("drive_controller", file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def exact_line(text):
    m = re.search(r"exact: tracking rms (\S+) mm, max (\S+) mm, layer height rms (\S+) mm, "
                  r"(\d+) steps", text)
    assert m, text
    return [float(m.group(i)) for i in (1, 2, 3)] + [int(m.group(4))]


def test_the_python_plant_tracks_as_examples_drive_controller_to_1e_9():
    binary = os.environ.get("PPFC_DRIVE_CONTROLLER",
                            os.path.join(SOURCE, "build", "tests", "python",
                                         "drive_controller_reference"))
    cpp = subprocess.run([binary, URDF], capture_output=True, text=True)
    assert cpp.returncode == 0, cpp.stdout + cpp.stderr
    track, track_max, gap, steps = exact_line(cpp.stdout)
    py_track, py_max, py_gap, e, _ = example().run(URDF)
    print("C++ tracking rms %.17g mm, Python %.17g mm (difference %.3g mm)" % (
        track, py_track, py_track - track))
    print("C++ layer height rms %.17g mm, Python %.17g mm (difference %.3g mm)" % (
        gap, py_gap, py_gap - gap))
    assert e["completed"] and e["steps"] == steps
    assert abs(py_track - track) <= 1e-9
    assert abs(py_max - track_max) <= 1e-9
    assert abs(py_gap - gap) <= 1e-9
    assert 0 < py_track < 0.266


def test_forward_kinematics_is_the_runs_tool_pose(cli_short):
    run = ppfc.load_run(cli_short)
    model = ppfc.RobotModel.from_urdf_file(URDF)
    assert model.dof == 7 and len(model.joint_names) == 7
    for i in (0, len(run.trace) // 2, len(run.trace) - 1):
        row = run.trace[i]
        q = np.array([row["q%d" % j] for j in range(1, 8)])
        kin = ppfc.forward_kinematics(model, q)
        assert np.allclose(kin.p, [row["px"], row["py"], row["pz"]], atol=1e-12, rtol=0)
        assert np.allclose(kin.n, [row["nx"], row["ny"], row["nz"]], atol=1e-12, rtol=0)
        assert kin.J.shape == (6, 7)


def straight_path(kin, length=10e-3, points=21):
    e1 = np.cross(kin.n, [1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    start = kin.p + 0.8e-3 * kin.n
    p = np.array([start + s * e1 for s in np.linspace(0, length, points)]).T
    return ppfc.Path(p, np.repeat(kin.n.reshape(3, 1), points, axis=1))


def test_scenario_controllers_are_paper_plus_and_clik():
    model = ppfc.RobotModel.from_urdf_file(URDF)
    q = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
    path = straight_path(ppfc.forward_kinematics(model, q))
    paper = ppfc.Controller.from_scenario(scenario("short.yaml"), model, path)
    plus = ppfc.Controller.from_scenario(scenario("short.yaml"), model, path,
                                         overlays=[scenario("tuned/plus.yaml")])
    clik = ppfc.Controller.from_scenario(scenario("short.yaml"), model, path,
                                         sets=["controller.kind=clik"])
    assert isinstance(paper, ppfc.PathFollowingController)
    assert paper.config.projection == ppfc.Projection.joint
    assert isinstance(plus, ppfc.PathFollowingController)
    assert plus.config.projection == ppfc.Projection.task
    assert plus.config.ocp.alignment == ppfc.AlignmentNormal.reference
    assert isinstance(clik, ppfc.ClikController)
    # each one steps from Python: the tool moves along the path
    for controller in (paper, plus, clik):
        inp, out = ppfc.ControlInput(7), ppfc.ControlOutput(7)
        inp.q = q
        inp.qd = np.zeros(7)
        for _ in range(50):
            kin = ppfc.forward_kinematics(model, inp.q)
            inp.reading = ppfc.SensorReading(0.8e-3, True)
            status = controller.update(inp, out)
            assert status in (ppfc.StepStatus.ok, ppfc.StepStatus.fallback)
            inp.qd = out.qd_command
            inp.q = inp.q + 0.01 * inp.qd
        assert out.location.lambda_ > 1e-3 or out.location.k > 0
        assert np.all(np.isfinite(out.qd_command))


def test_sizes_are_checked_at_the_edge():
    model = ppfc.RobotModel.from_urdf_file(URDF)
    q = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
    path = straight_path(ppfc.forward_kinematics(model, q))
    controller = ppfc.PathFollowingController(model, path)
    with pytest.raises(ValueError, match="7 joints"):
        controller.update(ppfc.ControlInput(6), ppfc.ControlOutput(7))
    with pytest.raises(ValueError, match="ControlOutput"):
        controller.update(ppfc.ControlInput(7), ppfc.ControlOutput(3))
    with pytest.raises(ValueError, match="7 joint angles"):
        ppfc.forward_kinematics(model, np.zeros(3))


def test_a_bad_path_and_a_bad_urdf_raise_ppfc_error(tmp_path):
    with pytest.raises(ppfc.Error):
        ppfc.Path(np.zeros((3, 3)), np.tile([[0.0], [0.0], [1.0]], 3))
    with pytest.raises(ppfc.Error, match="none.urdf"):
        ppfc.RobotModel.from_urdf_file(str(tmp_path / "none.urdf"))
