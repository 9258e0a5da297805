#!/usr/bin/python3
"""Plots of one ppfc-sim run folder, written into it as PNGs.

    scripts/plot_run.py RUN_DIR

Every curve is read from the folder as the run wrote it (docs/usage.md,
"Outputs of a run"); nothing here computes path geometry of its own.

- path_plan.png: left, the printed tool path against the achievable one (what
  a perfect controller prints through the calibration error, no
  registration), coloured by the distance between them (printed.csv's
  tracked_* and tracking_mm, the tracking metrics' samples); right, the
  printed path registered onto the desired tool path (P_d lifted by h_d,
  path.csv's tool_*), the paper's Fig. 6 and Table II measure;
- path_3d.png: the same registered paths in 3-D;
- speed_along_path.png: the tool's speed along the achievable path while
  extruding (printed.csv's speed_mm_s), against pdot_d;
- angle_error.png: tool axis against the desired normal along the path
  (Fig. 7; printed.csv's angle_deg over path_arc_mm);
- layer_height.png: measured and true gap over time, with h_d;
- solve_time.png: histogram of the OCP solve times;
- skin.png: what the skin got, in the skin's own frame: left, the bead where
  it landed against the intended path (the plan carried onto the true
  skin), coloured by the bead's placement error along the skin
  (deposit.csv's placement_mm); right, that error and the true gap's error
  over time, beside the robot's own view of its layer height.

Needs only Debian's python3-numpy and python3-matplotlib.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Columns of a run folder's CSV (one dialect: standard CSV with a header),
    numbers as float arrays, text kept."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] for r in rows]
        try:
            cols[name] = np.array([float(v) if v != "" else np.nan for v in values])
        except ValueError:
            cols[name] = np.array(values)
    return cols


def xyz(cols, x="x", y="y", z="z"):
    return np.stack([cols[x], cols[y], cols[z]], 1)


def plan_view(origin, up):
    """points (m) to 2-D mm in the plane square to `up`, from origin"""
    z = up / np.linalg.norm(up)
    x = np.cross([0.0, 1.0, 0.0], z)
    if np.linalg.norm(x) < 1e-6:
        x = np.cross([1.0, 0.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return lambda q: np.stack([(q - origin) @ x, (q - origin) @ y], 1) * 1e3


def main(run_dir):
    trace = read_csv(os.path.join(run_dir, "trace.csv"))
    printed = read_csv(os.path.join(run_dir, "printed.csv"))
    path = read_csv(os.path.join(run_dir, "path.csv"))
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    with open(os.path.join(run_dir, "run.json")) as f:
        run = json.load(f)
    h = run["target_height_m"]
    ex = trace["extruding"] == 1

    normals = xyz(path, "nx", "ny", "nz")
    desired = xyz(path, "tool_x", "tool_y", "tool_z")
    tracked = xyz(printed, "tracked_x", "tracked_y", "tracked_z")
    # the printed path in the desired path's frame (the ICP's inverse)
    registered = xyz(printed, "registered_x", "registered_y", "registered_z")
    title = "%s: position rms %.3f mm (floor %.3f), tracking rms %.3f mm" % (
        metrics["scenario"], metrics["position_rms_mm"], metrics["position_floor_rms_mm"],
        metrics["tracking_rms_mm"])

    # plan view in a frame whose z is the mean normal
    plan = plan_view(desired[0], -normals.mean(axis=0))
    achievable = xyz(read_csv(os.path.join(run_dir, "achievable_path.csv")))
    fig, (ax_t, ax) = plt.subplots(1, 2, figsize=(15, 7))
    a2, q2 = plan(achievable), plan(tracked)
    off = printed["tracking_mm"]
    ax_t.plot(a2[:, 0], a2[:, 1], "-", color="0.3", lw=1.0, label="achievable tool path")
    lines = ax_t.scatter(q2[:, 0], q2[:, 1], c=off, s=1.5, cmap="viridis",
                         vmin=0, vmax=max(1.0, off.max() if len(off) else 1.0),
                         label="printed tool path")
    fig.colorbar(lines, ax=ax_t, shrink=0.7, label="distance to the achievable path, mm")
    ax_t.set_aspect("equal")
    ax_t.set_xlabel("mm")
    ax_t.set_ylabel("mm")
    ax_t.set_title("%s (%s): tracking rms %.3f mm, max %.3f mm, coverage %.3f" % (
        metrics["scenario"], metrics["outcome"], metrics["tracking_rms_mm"],
        metrics["tracking_max_mm"], metrics["path_coverage"]), fontsize=9)
    ax_t.legend(loc="best", fontsize=8)
    d2, p2 = plan(desired), plan(registered)
    ax.plot(d2[:, 0], d2[:, 1], "-", color="0.3", lw=1.0, label="desired tool path (registered frame)")
    ax.plot(p2[:, 0], p2[:, 1], "-", color="tab:red", lw=0.8, alpha=0.8, label="printed tool path")
    ax.set_aspect("equal")
    ax.set_xlabel("mm")
    ax.set_ylabel("mm")
    ax.set_title(title, fontsize=9)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "path_plan.png"), dpi=150)
    plt.close(fig)

    fig = plt.figure(figsize=(8, 7))
    ax = fig.add_subplot(projection="3d")
    ax.plot(*(desired.T * 1e3), color="0.3", lw=1.0, label="desired")
    ax.plot(*(registered.T * 1e3), color="tab:red", lw=0.8, label="printed (registered)")
    ax.set_xlabel("x mm")
    ax.set_ylabel("y mm")
    ax.set_zlabel("z mm")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "path_3d.png"), dpi=150)
    plt.close(fig)

    # angle between the tool axis and (7) along the path
    s = printed["path_arc_mm"]
    angle = printed["angle_deg"]
    fig, ax = plt.subplots(figsize=(10, 4))
    ax.plot(s, angle, lw=0.8)
    ax.set_xlabel("arc length along the path, mm")
    ax.set_ylabel("angle between n and n_d,t, deg")
    ax.set_title("%s: angle rms %.3f deg, max %.3f deg" % (
        metrics["scenario"], metrics["angle_rms_deg"], metrics["angle_max_deg"]), fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "angle_error.png"), dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 4))
    t = trace["t"]
    ax.plot(t, trace["h_measured"] * 1e3, ".", ms=1.5, color="tab:blue", label="measured h_m")
    ax.plot(t, trace["h_true"] * 1e3, "-", lw=0.8, color="tab:orange", label="true gap")
    ax.axhline(h * 1e3, color="k", lw=0.8, ls="--", label="h_d")
    if ex.any():
        ax.axvspan(t[ex][0], t[ex][-1], color="0.9", zorder=0, label="extruding")
    ax.set_ylim(0, max(3 * h * 1e3, 1.0))
    ax.set_xlabel("t, s")
    ax.set_ylabel("gap, mm")
    ax.set_title("%s: layer height rms error %.4f mm, max %.4f mm" % (
        metrics["scenario"], metrics["layer_height_rms_error_mm"],
        metrics["layer_height_max_error_mm"]), fontsize=9)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "layer_height.png"), dpi=150)
    plt.close(fig)

    # speed along the achievable path while extruding
    if len(printed["t"]) >= 2:
        te = printed["t"]
        speed = printed["speed_mm_s"][1:]
        pd = run["path_speed_m_s"] * 1e3
        fig, ax = plt.subplots(figsize=(10, 4))
        ax.plot(te[1:], speed, lw=0.8, color="tab:blue", label="speed along the path")
        ax.axhline(pd, color="k", lw=0.8, ls="--", label="pdot_d")
        ax.axhline(2 * pd, color="tab:red", lw=0.8, ls=":", label="2 pdot_d")
        ax.axhline(0, color="0.5", lw=0.5)
        ax.set_xlabel("t, s")
        ax.set_ylabel("mm/s")
        ax.set_title("%s: speed along the path p5 %.2f, p50 %.2f, p95 %.2f, max %.2f mm/s; "
                     "backtrack %.3f mm" % (
                         metrics["scenario"], metrics["speed_along_path_p5_mm_s"],
                         metrics["speed_along_path_p50_mm_s"],
                         metrics["speed_along_path_p95_mm_s"],
                         metrics["speed_along_path_max_mm_s"], metrics["backtrack_mm"]),
                     fontsize=9)
        ax.legend(fontsize=8, loc="upper right")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "speed_along_path.png"), dpi=150)
        plt.close(fig)

    solve = trace["solve_us"][trace["solve_us"] > 0] * 1e-3
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.hist(solve, bins=80, color="tab:green")
    ax.set_yscale("log")
    ax.set_xlabel("OCP solve time, ms")
    ax.set_ylabel("control steps")
    ax.set_title("mean %.3f ms, p99 %.3f ms, max %.3f ms (%d solves)" % (
        metrics["solve_time_mean_ms"], metrics["solve_time_p99_ms"],
        metrics["solve_time_max_ms"], len(solve)), fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "solve_time.png"), dpi=150)
    plt.close(fig)
    plot_skin(run_dir, metrics, trace, h)
    print("plots in %s: path_plan.png path_3d.png speed_along_path.png angle_error.png "
          "layer_height.png solve_time.png skin.png" % run_dir)


def plot_skin(run_dir, metrics, trace, h):
    ic = read_csv(os.path.join(run_dir, "intended_path.csv"))
    dep = read_csv(os.path.join(run_dir, "deposit.csv"))
    intended = xyz(ic)
    inormals = xyz(ic, "nx", "ny", "nz")
    bead = xyz(dep)
    if len(bead) < 2:
        return
    placement = dep["placement_mm"]
    # plan view in a frame whose z is the intended path's mean outward normal
    plan = plan_view(intended[0], inormals.mean(axis=0))
    fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(15, 6.5))
    i2, b2 = plan(intended), plan(bead)
    ax.plot(i2[:, 0], i2[:, 1], "-", color="0.2", lw=1.0, label="intended path")
    dots = ax.scatter(b2[:, 0], b2[:, 1], c=placement, s=1.5, cmap="magma_r", vmin=0,
                      vmax=max(0.1, placement.max()), label="bead (where it landed)")
    fig.colorbar(dots, ax=ax, shrink=0.7, label="placement error along the skin, mm")
    ax.set_aspect("equal")
    ax.set_xlabel("mm")
    ax.set_ylabel("mm")
    ax.set_title("%s (%s), skin frame: bead placement rms %.3f mm (max %.3f), on target %.1f %%" % (
        metrics["scenario"], metrics["outcome"], metrics["bead_placement_rms_mm"],
        metrics["bead_placement_max_mm"], 100 * metrics["bead_on_target"]), fontsize=9)
    ax.legend(loc="best", fontsize=8)
    ax_t.plot(dep["t"], placement, lw=0.8, color="tab:purple", label="bead placement error")
    ax_t.plot(dep["t"], (dep["gap"] - h) * 1e3, lw=0.8, color="tab:orange",
              label="true gap - h_d (the skin's)")
    ex = trace["extruding"] == 1
    ax_t.plot(trace["t"][ex], (trace["h_true"][ex] - h) * 1e3, lw=0.6, ls="--", color="tab:blue",
              label="layer height - h_d (the robot's view)")
    ax_t.axhline(0, color="0.5", lw=0.5)
    ax_t.set_xlabel("t, s")
    ax_t.set_ylabel("mm")
    ax_t.set_title("true gap error rms %.4f mm (max %.4f); true angle rms %.3f deg" % (
        metrics["true_gap_rms_error_mm"], metrics["true_gap_max_error_mm"],
        metrics["true_angle_rms_deg"]), fontsize=9)
    ax_t.legend(fontsize=8, loc="upper left")
    ax_t.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "skin.png"), dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    main(sys.argv[1])
