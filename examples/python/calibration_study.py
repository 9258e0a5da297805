#!/usr/bin/env python3
"""A calibration study from Python: how far does the bead land from where it was meant, against
the calibration error's magnitude? scenarios/sweeps/calibration.yaml's trials (a calibration
translation and rotation drawn in a ball) run by ppfc.sweep on all cores, read into pandas, and
one figure: bead placement rms against the translation's magnitude, with a least-squares line.

    PYTHONPATH=build/python python3 examples/python/calibration_study.py --trials 16 --out runs/cal
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas  # noqa: E402

import ppfc  # noqa: E402


def magnitude(frame, key):
    """The length of a ball parameter's 3-vector, from its columns key[0], key[1], key[2]."""
    return np.sqrt(sum(frame["%s[%d]" % (key, i)] ** 2 for i in range(3)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=16)
    parser.add_argument("--jobs", type=int, default=0, help="0: all cores")
    parser.add_argument("--out", default="runs/calibration_study")
    parser.add_argument("--area", type=float, default=16.0, help="path.area_mm2 of each trial")
    a = parser.parse_args()

    sweep_file = os.path.join(ppfc.data_dir(), "scenarios", "sweeps", "calibration.yaml")
    study = ppfc.sweep(sweep_file, out=os.path.join(a.out, "sweep"), trials=a.trials,
                       jobs=a.jobs, set={"path.area_mm2": a.area}, restart=True)
    frame = pandas.DataFrame(study.trials)
    frame["translation_mm"] = magnitude(frame, "calibration.translation_mm")
    frame["rotation_deg"] = magnitude(frame, "calibration.rotation_deg")
    print(study)
    print(frame[["trial", "translation_mm", "rotation_deg", "bead_placement_rms_mm",
                 "tracking_rms_mm", "outcome"]].to_string(index=False))

    x, y = frame["translation_mm"], frame["bead_placement_rms_mm"]
    slope, intercept = np.polyfit(x, y, 1)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.scatter(x, y, s=18, label="trial")
    xs = np.linspace(0, max(x.max(), 1e-3), 50)
    ax.plot(xs, intercept + slope * xs, color="C1",
            label="least squares: %.3f mm + %.3f x" % (intercept, slope))
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("calibration translation error (mm)")
    ax.set_ylabel("bead placement rms (mm)")
    ax.set_title("%d trials of %s" % (len(frame), os.path.basename(sweep_file)))
    ax.legend()
    fig.tight_layout()
    png = os.path.join(a.out, "bead_placement_vs_calibration.png")
    fig.savefig(png, dpi=120)
    print("bead placement rms = %.4f mm + %.4f x translation error; figure %s" % (
        intercept, slope, png))
    return 0 if study.failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
