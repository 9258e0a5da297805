#!/usr/bin/python3
"""Plots of one ppfc-sim run folder, written into it as PNGs.

    scripts/plot_run.py RUN_DIR

- path_plan.png: left, the printed tool path against the achievable one (what
  a perfect controller prints through the calibration error, no
  registration), coloured by the distance between them (the tracking
  metrics); right, the printed path registered onto the desired tool path
  (P_d lifted by h_d), the paper's Fig. 6 and Table II measure;
- path_3d.png: the same registered paths in 3-D;
- speed_along_path.png: the tool's speed along the achievable path while
  extruding, against pdot_d (places along the path found as the metrics do);
- angle_error.png: tool axis against the desired normal along the path
  (Fig. 7);
- layer_height.png: measured and true gap over time, with h_d;
- solve_time.png: histogram of the OCP solve times;
- skin.png: what the skin got, in the skin's own frame: left, the bead where
  it landed against the intended path (the plan carried onto the true
  skin), coloured by the bead's placement error along the skin; right, that
  error and the true gap's error over time, beside the robot's own view of
  its layer height. A print over a region (region.csv) adds its edge and the
  area the bead covered; a print in pieces (pieces.csv) draws each piece
  apart, never the links between them.

Needs only Debian's python3-numpy and python3-matplotlib.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """Columns of a CSV with a header, numbers as float arrays, text kept."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    cols = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in rows]
        try:
            cols[name] = np.array([float(v) if v not in ("", "nan") else np.nan for v in values])
        except ValueError:
            cols[name] = np.array(values)
    return cols


def rotation_angle_deg(a, b):
    cross = np.linalg.norm(np.cross(a, b), axis=1)
    return np.degrees(np.arctan2(cross, np.sum(a * b, axis=1)))


def slerp_normals(normals, points, k, lam):
    """(7): n_d,k turned towards n_d,k+1 by the fraction lambda / dp_k."""
    a, b = normals[k], normals[k + 1]
    length = np.linalg.norm(points[k + 1] - points[k], axis=1)
    axis = np.cross(a, b)
    s = np.linalg.norm(axis, axis=1)
    theta = np.arctan2(s, np.sum(a * b, axis=1))
    r = np.where(s[:, None] > 1e-12, axis / np.maximum(s, 1e-300)[:, None], 0.0)
    phi = theta * np.clip(lam, 0, length) / length
    c, si = np.cos(phi)[:, None], np.sin(phi)[:, None]
    return a * c + np.cross(r, a) * si + r * np.sum(r * a, axis=1)[:, None] * (1 - c)


def places_along(path, points, window=3e-3):
    """arc length (m) of each point's closest point on the polyline, searched
    within `window` of the previous point's, and the path's direction there
    (the mean of both segments' at a vertex), as metrics/path_progress.hpp"""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    s0 = np.concatenate([[0.0], np.cumsum(seg)])
    dirs = np.diff(path, axis=0) / np.maximum(seg, 1e-30)[:, None]
    out, tangents, around = np.empty(len(points)), np.zeros((len(points), 3)), 0.0
    for i, p in enumerate(points):
        ks = np.nonzero((s0[1:] >= around - window) & (s0[:-1] <= around + window))[0]
        a, b = path[ks], path[ks + 1]
        d = b - a
        f = np.clip(np.sum((p - a) * d, 1) / np.maximum(np.sum(d * d, 1), 1e-30), 0, 1)
        dist = np.linalg.norm(a + f[:, None] * d - p, axis=1)
        j = np.argmin(dist)
        k = ks[j]
        around = s0[k] + f[j] * seg[k]
        tangent = dirs[k].copy()
        if f[j] <= 0 and k > 0:
            tangent += dirs[k - 1]
        elif f[j] >= 1 and k + 1 < len(dirs):
            tangent += dirs[k + 1]
        out[i], tangents[i] = around, tangent / np.linalg.norm(tangent)
    return out, tangents


def distance_to(path, points):
    """distance (m) from each point to the polyline's closest segment"""
    best = np.full(len(points), np.inf)
    for k in range(len(path) - 1):
        a, d = path[k], path[k + 1] - path[k]
        f = np.clip((points - a) @ d / max(d @ d, 1e-30), 0, 1)
        best = np.minimum(best, np.linalg.norm(a + f[:, None] * d - points, axis=1))
    return best


def piece_starts(run_dir, n_points):
    """a print in pieces (pieces.csv): True at each path point that starts a
    piece (the segment before it is a link, never printed); None otherwise"""
    f = os.path.join(run_dir, "pieces.csv")
    if not os.path.exists(f):
        return None
    piece = read_csv(f)["piece"]
    if len(piece) != n_points:
        return None
    return np.concatenate([[False], np.diff(piece) != 0])


def broken(xy, starts):
    """xy with a NaN row before each start, so that a line plot leaves the links out"""
    if starts is None or not starts.any():
        return xy
    return np.insert(np.asarray(xy, dtype=float), np.nonzero(starts)[0], np.nan, axis=0)


def printed_starts(starts, k_hat):
    """for printed points by their segment k_hat: True where a new piece begins"""
    if starts is None:
        return None
    piece = np.cumsum(starts)[np.clip(k_hat.astype(int), 0, len(starts) - 1)]
    return np.concatenate([[False], np.diff(piece) != 0])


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
    path = read_csv(os.path.join(run_dir, "path.csv"))
    with open(os.path.join(run_dir, "metrics.json")) as f:
        metrics = json.load(f)
    with open(os.path.join(run_dir, "registration.json")) as f:
        reg = json.load(f)
    T = np.array(reg["desired_to_printed"])
    h = reg["target_height_m"]

    points = np.stack([path["x"], path["y"], path["z"]], 1)
    normals = np.stack([path["nx"], path["ny"], path["nz"]], 1)
    desired = points - h * normals
    ex = trace["extruding"] == 1
    p = np.stack([trace["px"], trace["py"], trace["pz"]], 1)
    n = np.stack([trace["nx"], trace["ny"], trace["nz"]], 1)
    # the printed path in the desired path's frame (inverse of the ICP transform)
    R, t = T[:3, :3], T[:3, 3]
    printed = (p[ex] - t) @ R
    title = "%s: position rms %.3f mm (floor %.3f), tracking rms %.3f mm" % (
        metrics["scenario"], metrics["position_rms_mm"], metrics["position_floor_rms_mm"],
        metrics["tracking_rms_mm"])

    # plan view in a frame whose z is the mean normal
    plan = plan_view(desired[0], -normals.mean(axis=0))
    achievable_csv = read_csv(os.path.join(run_dir, "achievable_path.csv"))
    achievable = np.stack([achievable_csv["x"], achievable_csv["y"], achievable_csv["z"]], 1)
    fig, (ax_t, ax) = plt.subplots(1, 2, figsize=(15, 7))
    starts = piece_starts(run_dir, len(points))
    a2, q2 = broken(plan(achievable), starts), plan(p[ex])
    off = distance_to(achievable, p[ex]) * 1e3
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
    d2 = broken(plan(desired), starts)
    p2 = broken(plan(printed), printed_starts(starts, trace["k_hat"][ex]))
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
    ax.plot(*(broken(desired, starts).T * 1e3), color="0.3", lw=1.0, label="desired")
    ax.plot(*(broken(printed, printed_starts(starts, trace["k_hat"][ex])).T * 1e3),
            color="tab:red", lw=0.8, label="printed (registered)")
    ax.set_xlabel("x mm")
    ax.set_ylabel("y mm")
    ax.set_zlabel("z mm")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "path_3d.png"), dpi=150)
    plt.close(fig)

    # angle between the tool axis and (7) along the path
    k = trace["k_hat"][ex].astype(int)
    lam = trace["lambda"][ex]
    nd = slerp_normals(normals, points, k, lam)
    angle = rotation_angle_deg(n[ex], nd)
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    s = (arc[k] + np.clip(lam, 0, seg[k])) * 1e3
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
    if ex.sum() >= 2:
        _, tangents = places_along(achievable, p[ex])
        te = trace["t"][ex]
        along = np.sum(np.diff(p[ex], axis=0) * 0.5 * (tangents[1:] + tangents[:-1]), axis=1)
        speed = along / np.diff(te) * 1e3
        with open(os.path.join(run_dir, "scenario.yaml")) as f:
            pd = next((float(line.split(":")[1].split("#")[0]) for line in f
                       if line.strip().startswith("speed_mm_s:")), None)
        fig, ax = plt.subplots(figsize=(10, 4))
        ax.plot(te[1:], speed, lw=0.8, color="tab:blue", label="speed along the path")
        if pd is not None:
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


def placement_along_skin(intended, normals, points, segments, window=5e-3):
    """each point's distance to the intended polyline, among the segments
    within `window` of arc of the one the robot was following, with the part
    along the skin's normal there removed (as bead_placement_rms_mm measures
    it)"""
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(intended, axis=0), axis=1))])
    k = np.clip(segments, 0, len(intended) - 2)
    lo, hi = arc[k] - window, arc[k + 1] + window
    best = np.full(len(points), np.inf)
    along = np.zeros(len(points))
    for j in range(len(intended) - 1):
        a, d = intended[j], intended[j + 1] - intended[j]
        f = np.clip((points - a) @ d / max(d @ d, 1e-30), 0, 1)
        off = points - (a + f[:, None] * d)
        dist = np.linalg.norm(off, axis=1)
        nrm = (1 - f)[:, None] * normals[j] + f[:, None] * normals[j + 1]
        nrm /= np.linalg.norm(nrm, axis=1)[:, None]
        tangential = np.linalg.norm(off - np.sum(off * nrm, axis=1)[:, None] * nrm, axis=1)
        near = (arc[j + 1] >= lo) & (arc[j] <= hi)
        closer = near & (dist < best)
        best[closer] = dist[closer]
        along[closer] = tangential[closer]
    return along


def plot_region(ax, run_dir, metrics, plan, dep, bead):
    """a print over a region (region.csv): its edge, and the area the bead
    covered (each deposit point a disc of the bead's width there: its volume
    per mm over its gap); the title's tail"""
    f = os.path.join(run_dir, "region.csv")
    if not os.path.exists(f):
        return ""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    edge = read_csv(f)
    loops = edge["loop"].astype(int)
    for loop in np.unique(loops):
        q = np.stack([edge["x"], edge["y"], edge["z"]], 1)[loops == loop]
        e2 = plan(np.vstack([q, q[:1]]))
        ax.plot(e2[:, 0], e2[:, 1], "-", color="tab:green", lw=1.2,
                label="region's edge" if loop == 0 else None)
    gap = np.maximum(dep["gap"], 1e-9)
    width = np.clip(dep["volume_per_mm_mm3"] / (gap * 1e3), 0, None) if "volume_per_mm_mm3" in dep \
        else np.full(len(gap), 0.8)
    discs = [Circle((x, y), w / 2) for (x, y), w in zip(plan(bead), width) if w > 0]
    ax.add_collection(PatchCollection(discs, facecolor="tab:cyan", edgecolor="none", alpha=0.15,
                                      label="covered"))
    return "\nregion coverage %.2f %%, overfill %.2f %%, line spacing rms error %.4f mm, %d pieces" % (
        100 * metrics["region_coverage"], 100 * metrics["overfill_fraction"],
        metrics["line_spacing_rms_error_mm"], metrics["pieces"])


def plot_skin(run_dir, metrics, trace, h):
    intended_file = os.path.join(run_dir, "intended_path.csv")
    if not os.path.exists(intended_file) or "bead_placement_rms_mm" not in metrics:
        return
    ic = read_csv(intended_file)
    dep = read_csv(os.path.join(run_dir, "deposit.csv"))
    intended = np.stack([ic["x"], ic["y"], ic["z"]], 1)
    inormals = np.stack([ic["nx"], ic["ny"], ic["nz"]], 1)
    bead = np.stack([dep["x"], dep["y"], dep["z"]], 1)
    if len(bead) < 2:
        return
    # each bead point's trace row (the same instants), for the segment it was printing
    rows = np.searchsorted(trace["t"], dep["t"] - 1e-9)
    segments = trace["k_hat"][np.clip(rows, 0, len(trace["t"]) - 1)].astype(int)
    placement = placement_along_skin(intended, inormals, bead, segments) * 1e3
    # plan view in a frame whose z is the intended path's mean outward normal
    plan = plan_view(intended[0], inormals.mean(axis=0))
    fig, (ax, ax_t) = plt.subplots(1, 2, figsize=(15, 6.5))
    i2, b2 = broken(plan(intended), piece_starts(run_dir, len(intended))), plan(bead)
    region_title = plot_region(ax, run_dir, metrics, plan, dep, bead)
    ax.plot(i2[:, 0], i2[:, 1], "-", color="0.2", lw=1.0, label="intended path")
    dots = ax.scatter(b2[:, 0], b2[:, 1], c=placement, s=1.5, cmap="magma_r", vmin=0,
                      vmax=max(0.1, placement.max()), label="bead (where it landed)")
    fig.colorbar(dots, ax=ax, shrink=0.7, label="placement error along the skin, mm")
    ax.set_aspect("equal")
    ax.set_xlabel("mm")
    ax.set_ylabel("mm")
    ax.set_title("%s (%s), skin frame: bead placement rms %.3f mm (max %.3f), on target %.1f %%%s" % (
        metrics["scenario"], metrics["outcome"], metrics["bead_placement_rms_mm"],
        metrics["bead_placement_max_mm"], 100 * metrics["bead_on_target"], region_title),
        fontsize=9)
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
