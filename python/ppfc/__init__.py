"""ppfc: the PPFC testbed from Python (docs/python.md).

One closed-loop run, a run folder read back, a Monte-Carlo sweep on all cores,
the scenario schema and the metric registry, and the controller library for a
plant of your own::

    import ppfc
    run = ppfc.run("scenarios/nominal.yaml", set={"path.area_mm2": 100})
    run.metrics["tracking_rms_mm"], run.outcome
    run.trace["px"], run.trace.dtype.names        # trace.csv's columns
    pandas.DataFrame(run.trace)                    # as it is

    study = ppfc.sweep("scenarios/sweeps/calibration.yaml", trials=8, jobs=2)
    pandas.DataFrame(study.trials)

Everything calls the C++ that ppfc-sim calls (ppfc._core); the long calls
release the GIL. Bad input raises ppfc.ScenarioError with the command line's
message (file:line:column: key '...': expected ..., found ...).
"""

import json as _json
import os as _os
import tempfile as _tempfile

import numpy as _np

from . import _core
from ._core import (  # noqa: F401  (the controller library, as in C++)
    AlignmentNormal,
    ClikController,
    ClikGains,
    ControlInput,
    ControlOutput,
    Controller,
    ControllerConfig,
    CostGains,
    Error,
    IntegrationBase,
    Kinematics,
    LayerHeightGains,
    LimitOverrides,
    OcpConfig,
    Path,
    PathFollowingController,
    PreviousInput,
    Projection,
    RobotModel,
    ScenarioError,
    SegmentLocation,
    SensorReading,
    SolverOptions,
    SolveStats,
    SolveStatus,
    StepStatus,
    data_dir,
    forward_kinematics,
    keys,
    metrics,
    outcomes,
)

__all__ = [
    "run", "load_run", "sweep", "Run", "Sweep", "keys", "metrics", "metric_names", "outcomes",
    "data_dir", "Error", "ScenarioError", "Controller", "PathFollowingController",
    "ClikController", "RobotModel", "Path", "forward_kinematics", "ControlInput",
    "ControlOutput", "ControllerConfig", "LayerHeightGains", "ClikGains",
]


def metric_names():
    """metric_names() -> tuple of str: every metric of metrics.json, in the registry's order."""
    return tuple(m["name"] for m in _core.metrics())


def _structured(columns):
    """A dict of equal-length numpy columns as one structured array (pandas takes it as is)."""
    names = list(columns)
    rows = len(columns[names[0]]) if names else 0
    out = _np.empty(rows, dtype=[(n, columns[n].dtype) for n in names])
    for n in names:
        out[n] = columns[n]
    return out


def _yaml_value(value):
    """A Python value as the YAML text --set takes (a list as [a, b], a bool as true)."""
    if isinstance(value, str):
        return value
    return _json.dumps(value)


def _assignments(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return ["%s=%s" % (k, _yaml_value(v)) for k, v in set.items()]
    return list(set)


def _paths(files):
    if files is None:
        return []
    if isinstance(files, (str, _os.PathLike)):
        return [_os.fspath(files)]
    return [_os.fspath(f) for f in files]


class Run:
    """One closed-loop run: what ppfc-sim run computes and writes.

    metrics        dict: every metric by its registry name (ppfc.metric_names()), of its type
    outcome        str: how the run ended (ppfc.outcomes()); completed() says whether it did
    seed, scenario, scenario_hash   the rest of metrics.json
    trace          structured array: trace.csv's rows and columns (SI, base frame)
    path           structured array: path.csv (x, y, z, nx, ny, nz): P_d and N_d
    deposit        structured array: deposit.csv (t, x, y, z, gap, volume_per_mm_mm3)
    scenario_yaml  str: the resolved scenario (scenario.yaml)
    folder         str or None: the run folder, when there is one
    warnings       list of str: what building the world found worth saying
    """

    def __init__(self, data, folder=None):
        self.metrics = dict(data["metrics"])
        self.outcome = data["outcome"]
        self.seed = data["seed"]
        self.scenario = data["scenario"]
        self.scenario_hash = data["scenario_hash"]
        self.trace = _structured(data["trace"])
        self.path = _structured(data["path"])
        self.deposit = _structured(data["deposit"])
        self.scenario_yaml = data["scenario_yaml"]
        self.warnings = list(data["warnings"])
        self.folder = folder

    def completed(self):
        """True when the path printed to its end (ppfc-sim run's exit 0)."""
        return self.outcome == "completed"

    def __repr__(self):
        return "<ppfc.Run %s: %s, tracking rms %.4f mm, %d trace rows%s>" % (
            self.scenario, self.outcome, self.metrics["tracking_rms_mm"], len(self.trace),
            ", in " + self.folder if self.folder else "")


def run(scenario, overlays=None, set=None, seed=None, out=None, quiet=True):
    """run(scenario, overlays=[], set={}, seed=None, out=None, quiet=True) -> Run

    One closed-loop run, as `ppfc-sim run SCENARIO [--overlay F]... [--set K=V]... --out DIR`:
    the scenario file, each overlay laid over it, then the assignments of set (a dict
    {"path.pattern": "spiral", "calibration.translation_mm": [1, 0, -2]} or a list of
    "key=value" strings), then seed. out: the run folder to write (None: none). quiet=False
    shows ppfc-sim's progress on stderr. The GIL is released while it runs.
    Raises ppfc.ScenarioError on bad input, naming file, line, column and key.
    """
    import warnings

    out_dir = "" if out is None else _os.fspath(out)
    data = _core._run(_os.fspath(scenario), _paths(overlays), _assignments(set), seed, out_dir,
                      quiet)
    for w in data["warnings"]:
        warnings.warn("%s: %s" % (scenario, w), stacklevel=2)
    return Run(data, out_dir or None)


def load_run(folder):
    """load_run(folder) -> Run: a finished run folder (ppfc-sim run --out, or run(out=...)),
    read back through the same typed rows as a run in memory. Raises ppfc.Error naming the
    file (and line) that is missing or malformed."""
    folder = _os.fspath(folder)
    return Run(_core._load_run(folder), folder)


def _column(cells):
    """A CSV column's text cells as the narrowest numpy type that holds them all."""
    for kind in (_np.int64, _np.uint64, _np.float64):
        try:
            return _np.array([kind(c) if c != "" else _np.nan for c in cells], dtype=kind)
        except (ValueError, OverflowError, TypeError):
            continue
    return _np.array(cells, dtype=str)


class Sweep:
    """A Monte-Carlo study: what ppfc-sim sweep writes.

    trials         structured array: trials.csv (a row per trial: its draws, its metrics)
    summary        dict: summary.json (per metric: label, unit, mean, std, p5, p50, p95, max)
    folder         str: the study's folder (trials.csv, summary.json, summary.md, sweep.png)
    runs, skipped, failures, wall_time_s   what this call ran
    """

    def __init__(self, data, folder):
        table = data["trials"]
        rows = table["rows"]
        self.trials = _structured(
            {name: _column([r[i] for r in rows]) for i, name in enumerate(table["header"])})
        self.folder = folder
        self.runs = data["runs"]
        self.skipped = data["skipped"]
        self.failures = data["failures"]
        self.wall_time_s = data["wall_time_s"]
        summary = _os.path.join(folder, "summary.json")
        self.summary = _json.load(open(summary)) if _os.path.exists(summary) else {}

    def __repr__(self):
        return "<ppfc.Sweep %s: %d trials (%d run, %d failed), %.1f s>" % (
            self.folder, len(self.trials), self.runs, self.failures, self.wall_time_s)


def sweep(file, out=None, trials=None, seed=None, jobs=0, shard="0/1", overlays=None, set=None,
          resume=False, restart=False, keep_runs=False, quiet=True):
    """sweep(file, out=None, trials=None, seed=None, jobs=0, shard="0/1", overlays=[], set={},
    resume=False, restart=False, keep_runs=False, quiet=True) -> Sweep

    Monte-Carlo trials, as `ppfc-sim sweep FILE --out DIR ...`, through the same batch engine:
    jobs parallel trials (0: all cores), the GIL released. out None: a new temporary folder
    (Sweep.folder names it). Raises ppfc.ScenarioError on a bad sweep file, naming its line.
    """
    if out is None:
        folder = _os.path.join(_tempfile.mkdtemp(prefix="ppfc_sweep_"), "sweep")
    else:
        folder = _os.fspath(out)
    data = _core._sweep(_os.fspath(file), folder, trials, seed, jobs, shard, _paths(overlays),
                        _assignments(set), resume, restart, keep_runs, quiet)
    return Sweep(data, folder)
