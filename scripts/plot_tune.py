#!/usr/bin/python3
"""The plot of a tune folder (ppfc-sim tune), written into it as tune.png.

    scripts/plot_tune.py TUNE_DIR

The first panel: the objective of each evaluation (log scale when it spans
more than a decade) with the running best of the feasible ones; infeasible
evaluations are red crosses drawn at the top of the panel (their objective
is the penalty). Then one panel per parameter: its value at each evaluation
(log scale for parameters that were searched in log10), the best point's
marked. Needs python3-matplotlib and python3-numpy only.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402


def read_history(tune_dir):
    with open(os.path.join(tune_dir, "history.csv")) as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if len(r) == len(header)]
    columns = {name: np.array([float(r[i]) for r in rows]) for i, name in enumerate(header)}
    params = header[1:header.index("objective")]
    return columns, params


def parameter_specs(tune_dir):
    """key -> (min, max, log) from tune_spec.json, empty when it is missing"""
    try:
        with open(os.path.join(tune_dir, "tune_spec.json")) as f:
            spec = json.load(f)
        return {p["key"]: (p["min"], p["max"], p.get("log", False))
                for p in spec.get("parameters", [])}
    except (OSError, ValueError, KeyError):
        return {}


def main(tune_dir):
    columns, params = read_history(tune_dir)
    n = len(columns["evaluation"])
    if n == 0:
        print("%s: no evaluations yet" % tune_dir)
        return 1
    index = columns["evaluation"]
    objective = columns["objective"]
    feasible = columns["feasible"] != 0
    specs = parameter_specs(tune_dir)

    running = np.full(n, np.nan)
    best, best_i = math.inf, -1
    for i in range(n):
        if feasible[i] and objective[i] < best:
            best, best_i = objective[i], i
        running[i] = best if best_i >= 0 else np.nan

    panels = 1 + len(params)
    cols = min(3, panels)
    rows = (panels + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.4 * rows), squeeze=False)
    ax = axes.flat[0]
    ok = objective[feasible]
    ax.plot(index[feasible], ok, "o", ms=4, color="tab:blue", label="feasible")
    ax.step(index, running, where="post", color="tab:green", label="running best")
    if (~feasible).any():
        top = ok.max() * 1.5 if ok.size else 1.0
        ax.plot(index[~feasible], np.full((~feasible).sum(), top), "x", color="tab:red",
                label="infeasible (%d)" % (~feasible).sum())
    if ok.size and ok.min() > 0 and ok.max() / ok.min() > 10:
        ax.set_yscale("log")
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective")
    ax.set_title("objective" + (", best %.4g at %d" % (best, best_i) if best_i >= 0 else ""))
    ax.legend(fontsize=8)

    for ax, name in zip(list(axes.flat)[1:], params):
        v = columns[name]
        ax.plot(index[feasible], v[feasible], "o", ms=4, color="tab:blue")
        ax.plot(index[~feasible], v[~feasible], "x", color="tab:red")
        if best_i >= 0:
            ax.plot([index[best_i]], [v[best_i]], "*", ms=12, color="tab:green")
        if name in specs:
            lo, hi, log = specs[name]
            if log:
                ax.set_yscale("log")
            ax.set_ylim(lo, hi)  # the search interval
        ax.set_xlabel("evaluation")
        ax.set_title(name)
    for ax in list(axes.flat)[:panels]:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in list(axes.flat)[panels:]:
        ax.axis("off")
    fig.suptitle("%s: %d evaluations" % (os.path.basename(os.path.normpath(tune_dir)), n))
    fig.tight_layout()
    out = os.path.join(tune_dir, "tune.png")
    fig.savefig(out, dpi=110)
    print("wrote %s" % out)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
