"""The long calls release the GIL: Python code runs beside them (what lets ppfc.sweep's
threads and a notebook's other work go on; their speed-up is measured by
tests/python/bench_sweep.py, not asserted here)."""

import threading
import time

import ppfc
from conftest import scenario


def python_steps_during(call):
    """How many times a Python loop woke up in the middle 60 % of call()'s run in another
    thread: none when call() holds the GIL throughout."""
    window = []
    done = threading.Event()

    def worker():
        window.append(time.monotonic())
        try:
            call()
        finally:
            window.append(time.monotonic())
            done.set()

    stamps = []
    thread = threading.Thread(target=worker)
    thread.start()
    while not done.is_set():
        time.sleep(0.001)
        stamps.append(time.monotonic())
    thread.join()
    t0, t1 = window
    return sum(1 for s in stamps if t0 + 0.2 * (t1 - t0) < s < t1 - 0.2 * (t1 - t0))


def test_run_releases_the_gil(tmp_path):
    # the binding itself, so that no Python code of the package runs inside the window
    steps = python_steps_during(
        lambda: ppfc._core._run(scenario("short.yaml"), [], [], None, str(tmp_path / "r"), True))
    assert steps > 10, steps


def test_sweep_releases_the_gil(tmp_path):
    steps = python_steps_during(lambda: ppfc._core._sweep(
        scenario("sweeps/calibration.yaml"), str(tmp_path / "s"), 1, None, 1, "0/1", [],
        ["path.area_mm2=16"], False, False, False, True))
    assert steps > 10, steps


def test_the_probe_sees_nothing_beside_a_call_that_holds_the_gil():
    # builtin sum over a range runs in C without letting another thread in
    assert python_steps_during(lambda: sum(range(10**8))) == 0
