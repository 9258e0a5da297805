#!/usr/bin/env python3
"""How much calibration error can a print afford? scenarios/sweeps/calibration_full.yaml's
trials (a calibration translation up to 3 mm and a rotation up to 2 deg, each uniform in
direction and length) for the paper's PPFC and for PPFC+ (scenarios/tuned/plus.yaml), each as
shipped and under the lab preset (scenarios/realism/lab.yaml), run by ppfc.sweep on all cores.

For each of the four, with the limit L on bead placement rms (default 0.3 mm):
  - the largest translation magnitude m* whose trials stay within L at p95: the trials sorted
    by |translation|, m* is the magnitude of the last trial before the first prefix (of at
    least --min-trials trials) whose 95th percentile exceeds L; a trial that did not complete
    counts as over the limit. Its uncertainty: the 5th and 95th percentiles of m* over
    bootstrap resamples of the trials;
  - each parameter's influence on each metric: Spearman's rank correlation, and a first-order
    variance share (the correlation ratio over quantile bins: var(E[y | x]) / var(y)), which
    the independent uniform draws allow.
Writes OUT/calibration_limit.md, OUT/calibration_limit.png and OUT/ranking.png.

    PYTHONPATH=build/python python3 examples/python/calibration_limit.py --trials 80 \\
        --area 100 --out runs/calibration_limit
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ppfc  # noqa: E402

METRIC = "bead_placement_rms_mm"
RANKED = ["bead_placement_rms_mm", "bead_placement_max_mm", "bead_on_target",
          "tracking_rms_mm", "layer_height_rms_error_mm", "true_angle_rms_deg"]
T, R = "calibration.translation_mm", "calibration.rotation_deg"


def studies(data):
    """The four studies: a name and the overlays laid over each trial."""
    plus = os.path.join(data, "scenarios", "tuned", "plus.yaml")
    lab = os.path.join(data, "scenarios", "realism", "lab.yaml")
    return [("paper", []), ("PPFC+", [plus]), ("paper, lab", [lab]), ("PPFC+, lab", [lab, plus])]


def parameters(trials):
    """The swept values of each trial: the two magnitudes, then each component."""
    out = {}
    for key, unit in ((T, "mm"), (R, "deg")):
        parts = [trials["%s[%d]" % (key, i)] for i in range(3)]
        out["%s magnitude (%s)" % (key.split(".")[1].split("_")[0], unit)] = np.sqrt(
            sum(p ** 2 for p in parts))
        for i, axis in enumerate("xyz"):
            out["%s %s (%s)" % (key.split(".")[1].split("_")[0], axis, unit)] = parts[i]
    return out


def limit_magnitude(m, y, limit, min_trials):
    """m*: the magnitude of the last trial before the first prefix (by magnitude) whose p95
    exceeds limit; inf when none does, nan when the first min_trials already do."""
    order = np.argsort(m)
    # a trial over every limit (inf) as a finite number, so that p95's interpolation stays one
    m, y = m[order], np.where(np.isfinite(y[order]), y[order], 1e300)
    for k in range(min_trials, len(m) + 1):
        if np.percentile(y[:k], 95) > limit:
            return m[k - 2] if k > min_trials else np.nan
    return np.inf


def bootstrap(m, y, limit, min_trials, draws=400, seed=29):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(draws):
        i = rng.integers(0, len(m), len(m))
        out.append(limit_magnitude(m[i], y[i], limit, min_trials))
    out = np.array(out)
    # none of the range held: 0; all of it: its largest magnitude
    out = np.where(np.isnan(out), 0.0, np.where(np.isinf(out), np.max(m), out))
    return np.percentile(out, 5), np.percentile(out, 95)


def spearman(x, y):
    ok = np.isfinite(x) & np.isfinite(y)
    rx = np.argsort(np.argsort(x[ok])).astype(float)
    ry = np.argsort(np.argsort(y[ok])).astype(float)
    if rx.std() == 0 or ry.std() == 0:
        return np.nan
    return float(np.corrcoef(rx, ry)[0, 1])


def variance_share(x, y, bins=6):
    """var(E[y | x in a quantile bin]) / var(y): the first-order share, biased up by about
    (bins - 1) / trials for a parameter of no influence."""
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    edges = np.quantile(x, np.linspace(0, 1, bins + 1))
    which = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, bins - 1)
    means = np.array([y[which == b].mean() for b in range(bins) if np.any(which == b)])
    counts = np.array([np.sum(which == b) for b in range(bins) if np.any(which == b)])
    total = y.var()
    return float(np.sum(counts * (means - y.mean()) ** 2) / len(y) / total) if total > 0 else 0.0


def analyse(name, study, limit, min_trials):
    t = study.trials
    completed = t["outcome"] == "completed"
    y = np.where(completed, t[METRIC], np.inf)  # a print that did not end is over any limit
    p = parameters(t)
    m = p["translation magnitude (mm)"]
    ranking = {metric: {k: (spearman(v, t[metric]), variance_share(v, t[metric]))
                        for k, v in p.items()} for metric in RANKED}
    return {"name": name, "trials": len(t), "failed": int(np.sum(~completed)), "m": m,
            "r": p["rotation magnitude (deg)"], "y": y,
            "star": limit_magnitude(m, y, limit, min_trials),
            "band": bootstrap(m, y, limit, min_trials), "ranking": ranking,
            "first": float(np.sort(m)[min(min_trials, len(m)) - 1]),
            "p95_all": float(np.percentile(y, 95)), "folder": study.folder}


def words(star, band, top, first):
    if np.isnan(star):
        return "exceeded already by the smallest errors drawn (up to %.2f mm)" % first
    if np.isinf(star):
        return "holds over the whole range drawn (up to %.2f mm)" % top
    return "holds up to %.2f mm (bootstrap 5-95 %%: %.2f-%.2f mm)" % (star, band[0], band[1])


def figure_limit(results, limit, png):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, sharey=True)
    top = max(float(np.nanmax(np.where(np.isfinite(r["y"]), r["y"], np.nan))) for r in results)
    for ax, r in zip(axes.flat, results):
        order = np.argsort(r["m"])
        m, y = r["m"][order], r["y"][order]
        p95 = [np.percentile(y[:k], 95) if k >= 10 else np.nan for k in range(1, len(m) + 1)]
        sc = ax.scatter(m, np.where(np.isfinite(y), y, top), c=r["r"][order], s=14,
                        cmap="viridis", vmin=0, vmax=2, label="trial")
        ax.plot(m, np.where(np.isfinite(p95), p95, np.nan), "C1-",
                label="p95 of the trials up to this magnitude")
        ax.axhline(limit, color="C3", ls="--", lw=1, label="limit %.2f mm" % limit)
        if np.isfinite(r["star"]):
            ax.axvline(r["star"], color="k", ls=":", lw=1, label="holds up to %.2f mm" % r["star"])
        held = ("holds up to %.2f mm" % r["star"] if np.isfinite(r["star"]) else
                "holds throughout" if np.isinf(r["star"]) else "exceeded from the start")
        ax.set_title("%s: %d trials, %s" % (r["name"], r["trials"], held), fontsize=10)
        ax.set_xlim(0, 1.02 * float(np.max(r["m"])))
        ax.set_ylim(0, 1.05 * top)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("calibration translation error (mm)")
    for ax in axes[:, 0]:
        ax.set_ylabel("bead placement rms (mm)")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.colorbar(sc, ax=axes, label="calibration rotation error (deg)", shrink=0.8)
    fig.savefig(png, dpi=120)
    plt.close(fig)


def figure_ranking(results, png):
    """Each parameter's influence on bead placement: the rank correlation (a monotone
    effect, with its sign) and the variance share (any effect, an even one too)."""
    names = list(results[0]["ranking"][METRIC])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharex=True)
    width = 0.8 / len(results)
    x = np.arange(len(names))
    for j, r in enumerate(results):
        for k, ax in enumerate(axes):
            ax.bar(x + j * width, [r["ranking"][METRIC][n][k] for n in names], width,
                   label=r["name"])
    axes[0].set_ylim(-1, 1)
    axes[0].axhline(0, color="k", lw=0.5)
    axes[0].set_ylabel("rank correlation with bead placement rms")
    axes[1].set_ylim(0, 1)
    axes[1].set_ylabel("share of bead placement's variance")
    for ax in axes:
        ax.set_xticks(x + 0.4 - width / 2)
        ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)


def markdown(results, limit, a, sweep):
    lines = ["# How much calibration error can a print afford?", "",
             "%s, %d trials each, path.area_mm2 = %g; limit: bead placement "
             "rms <= %.2f mm at p95 (prefixes of at least %d trials)." % (
                 sweep, a.trials, a.area, limit, a.min_trials), "",
             "| study | trials | not completed | p95 over all trials (mm) | the limit |",
             "|---|---|---|---|---|"]
    for r in results:
        lines.append("| %s | %d | %d | %.3f | %s |" % (
            r["name"], r["trials"], r["failed"], r["p95_all"],
            words(r["star"], r["band"], float(np.max(r["m"])), r["first"])))
    for r in results:
        lines += ["", "## %s: influence on each metric (Spearman rho; variance share)" % r["name"],
                  "", "| parameter | " + " | ".join(RANKED) + " |",
                  "|---|" + "---|" * len(RANKED)]
        for n in r["ranking"][METRIC]:
            lines.append("| %s | " % n + " | ".join(
                "%+.2f; %.2f" % r["ranking"][metric][n] for metric in RANKED) + " |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sweep", help="the sweep file (default: calibration_full.yaml)")
    parser.add_argument("--trials", type=int, default=80)
    parser.add_argument("--area", type=float, default=100.0, help="path.area_mm2 of each trial")
    parser.add_argument("--jobs", type=int, default=0, help="0: all cores")
    parser.add_argument("--limit", type=float, default=0.3, help="bead placement rms, mm")
    parser.add_argument("--min-trials", type=int, default=20)
    parser.add_argument("--out", default="runs/calibration_limit")
    parser.add_argument("--restart", action="store_true",
                        help="run every trial again (default: keep the trials already in --out)")
    a = parser.parse_args()
    sweep_file = a.sweep or os.path.join(ppfc.data_dir(), "scenarios", "sweeps",
                                         "calibration_full.yaml")
    results = []
    for name, overlays in studies(ppfc.data_dir()):
        folder = os.path.join(a.out, name.replace(", ", "_").replace("+", "plus"))
        kept = os.path.exists(os.path.join(folder, "trials.csv"))
        study = ppfc.sweep(sweep_file, out=folder, trials=a.trials, jobs=a.jobs,
                           overlays=overlays, set={"path.area_mm2": a.area},
                           restart=a.restart, resume=kept and not a.restart)
        print(study, file=sys.stderr)
        results.append(analyse(name, study, a.limit, a.min_trials))
    figure_limit(results, a.limit, os.path.join(a.out, "calibration_limit.png"))
    figure_ranking(results, os.path.join(a.out, "ranking.png"))
    text = markdown(results, a.limit, a, os.path.basename(sweep_file))
    with open(os.path.join(a.out, "calibration_limit.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
