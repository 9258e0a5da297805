#!/usr/bin/env python3
"""ppfc.sweep's wall time on J cores (a benchmark, not a test: ctest does not run it).

    PYTHONPATH=build/python farm-bench -n 3 -- python3 tests/python/bench_sweep.py --jobs 2 \\
        --vs 'python3 tests/python/bench_sweep.py --jobs 1'
"""

import argparse
import os
import shutil
import tempfile
import time

import ppfc

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

parser = argparse.ArgumentParser()
parser.add_argument("--jobs", type=int, default=0)
parser.add_argument("--trials", type=int, default=4)
parser.add_argument("--area", type=float, default=16.0)
a = parser.parse_args()
folder = tempfile.mkdtemp(prefix="ppfc_bench_")
try:
    start = time.monotonic()
    study = ppfc.sweep(os.path.join(ROOT, "scenarios", "sweeps", "calibration.yaml"),
                       out=os.path.join(folder, "sweep"), trials=a.trials, jobs=a.jobs,
                       set={"path.area_mm2": a.area})
    print("%d trials on %d jobs: %.2f s (engine %.2f s), %d failed" % (
        len(study.trials), a.jobs, time.monotonic() - start, study.wall_time_s, study.failures))
finally:
    shutil.rmtree(folder)
