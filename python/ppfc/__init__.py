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
    ppfc.compare(["scenarios/nominal.yaml"], ["paper", "plus"], seeds=2).table
    ppfc.budget(["scenarios/nominal.yaml"], "scenarios/realism/lab.yaml", ["paper"], seeds=1)

Everything calls the C++ that ppfc-sim calls (ppfc._core); the long calls
release the GIL. A run's tables and a study's table are its folder's CSV files,
read by the folder's own reader: a column of numbers is float64 (each the
double the run wrote), any other a str column. Bad input raises ppfc.ScenarioError with the command line's
message (file:line:column: key '...': expected ..., found ...).
"""

import json as _json
import os as _os
import shutil as _shutil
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
    "run", "load_run", "sweep", "compare", "budget", "Run", "Study", "Sweep", "keys", "metrics", "metric_names", "outcomes",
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
    """One closed-loop run: what ppfc-sim run computes and writes, read from its folder.

    metrics        dict: every metric by its registry name (ppfc.metric_names()), of its type
    outcome        str: how the run ended (ppfc.outcomes()); completed() says whether it did
    seed, scenario, scenario_hash   the rest of metrics.json
    trace          structured array: trace.csv's rows and columns (SI, base frame)
    printed        structured array: printed.csv, the samples of the robot-view metrics
    path           structured array: path.csv (x, y, z, nx, ny, nz, tool_x, ...): P_d, N_d
    deposit        structured array: deposit.csv, the bead where it landed (skin frame)
    registration   4x4 array: registration.json's transform, desired -> printed
    dof, target_height, path_speed   run.json's constants (h_d in m, pdot_d in m/s)
    scenario_yaml  str: the resolved scenario (scenario.yaml)
    folder         str or None: the run folder, when it was kept
    warnings       list of str: what building the world found worth saying
    """

    def __init__(self, data, folder=None):
        self.metrics = dict(data["metrics"])
        self.outcome = data["outcome"]
        self.seed = data["seed"]
        self.scenario = data["scenario"]
        self.scenario_hash = data["scenario_hash"]
        self.trace = _structured(data["trace"])
        self.printed = _structured(data["printed"])
        self.path = _structured(data["path"])
        self.deposit = _structured(data["deposit"])
        self.registration = _np.array(data["registration"])
        self.dof = data["dof"]
        self.target_height = data["target_height"]
        self.path_speed = data["path_speed"]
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
    "key=value" strings), then seed. out: the run folder to write and keep (None: a temporary
    one, removed once read). The Run is read from the folder as load_run reads it. quiet=False
    shows ppfc-sim's progress on stderr. The GIL is released while it runs.
    Raises ppfc.ScenarioError on bad input, naming file, line, column and key.
    """
    import warnings

    if out is None:
        tmp = _tempfile.mkdtemp(prefix="ppfc_run_")
        try:
            data = _core._run(_os.fspath(scenario), _paths(overlays), _assignments(set), seed,
                              _os.path.join(tmp, "run"), quiet)
        finally:
            _shutil.rmtree(tmp, ignore_errors=True)
        folder = None
    else:
        folder = _os.fspath(out)
        data = _core._run(_os.fspath(scenario), _paths(overlays), _assignments(set), seed, folder,
                          quiet)
    for w in data["warnings"]:
        warnings.warn("%s: %s" % (scenario, w), stacklevel=2)
    return Run(data, folder)


def load_run(folder):
    """load_run(folder) -> Run: a finished run folder (ppfc-sim run --out, or run(out=...)),
    read by the folder's one reader, as ppfc-sim render and view read it. Raises ppfc.Error
    naming the file (and line) that is missing or malformed."""
    folder = _os.fspath(folder)
    return Run(_core._load_run(folder), folder)


class Study:
    """A study of the study engine: what ppfc-sim sweep, compare or budget writes.

    table          structured array: its journal (trials.csv, compare.csv, budget.csv), a row
                   per run: its labels, then every metric
    summary_md     str: summary.md as the study wrote it (what the command prints)
    folder         str: the study's folder (its CSV, summary.md, its pictures, runs/)
    runs, skipped, failures, wall_time_s   what this call ran
    """

    def __init__(self, data, folder):
        self.table = _structured(data["table"])
        self.summary_md = data["summary"]
        self.folder = folder
        self.runs = data["runs"]
        self.skipped = data["skipped"]
        self.failures = data["failures"]
        self.wall_time_s = data["wall_time_s"]

    def __repr__(self):
        return "<ppfc.%s %s: %d rows (%d run, %d failed), %.1f s>" % (
            type(self).__name__, self.folder, len(self.table), self.runs, self.failures,
            self.wall_time_s)


class Sweep(Study):
    """A Monte-Carlo study (ppfc-sim sweep): a Study whose table is trials.csv.

    trials         the table (a row per trial: its draws, its metrics)
    summary        dict: summary.json (per metric: label, unit, mean, std, p5, p50, p95, max;
                   "analysis": "parameters", "influence" (Spearman's rho and the first-order
                   index per metric and parameter) and "limit_reach" (per limit and parameter,
                   the value up to which p95 holds it, "low" and "high" its 95 % interval))
    """

    def __init__(self, data, folder):
        super().__init__(data, folder)
        self.trials = self.table
        summary = _os.path.join(folder, "summary.json")
        self.summary = {}
        if _os.path.exists(summary):
            with open(summary) as f:
                self.summary = _json.load(f)


def _folder(out, kind):
    if out is None:
        return _os.path.join(_tempfile.mkdtemp(prefix="ppfc_%s_" % kind), kind)
    return _os.fspath(out)


def sweep(file, out=None, trials=None, seed=None, jobs=0, shard="0/1", overlays=None, set=None,
          resume=False, restart=False, keep_runs=False, quiet=True):
    """sweep(file, out=None, trials=None, seed=None, jobs=0, shard="0/1", overlays=[], set={},
    resume=False, restart=False, keep_runs=False, quiet=True) -> Sweep

    Monte-Carlo trials, as `ppfc-sim sweep FILE --out DIR ...`, through the same batch engine:
    jobs parallel trials (0: all cores), the GIL released. out None: a new temporary folder
    (Sweep.folder names it). Raises ppfc.ScenarioError on a bad sweep file, naming its line.
    """
    folder = _folder(out, "sweep")
    data = _core._sweep(_os.fspath(file), folder, trials, seed, jobs, shard, _paths(overlays),
                        _assignments(set), resume, restart, keep_runs, quiet)
    return Sweep(data, folder)


def compare(scenarios, controllers, seeds=5, out=None, jobs=0, overlays=None, set=None,
            resume=False, restart=False):
    """compare(scenarios, controllers, seeds=5, out=None, jobs=0, overlays=[], set={},
    resume=False, restart=False) -> Study

    Controllers side by side, as `ppfc-sim compare SCENARIO... --controllers C,... --seeds N
    --out DIR`: every (scenario, controller, seed k = 1..seeds) run on jobs cores (0: all), the
    GIL released. controllers: "paper", "plus", "clik" or overlay .yaml files. Study.table is
    compare.csv; the folder also holds compare.md, summary.md, compare.png and runs/.
    """
    folder = _folder(out, "compare")
    data = _core._compare(_paths(scenarios), list(controllers), seeds, folder, jobs, resume,
                          restart, _paths(overlays), _assignments(set))
    return Study(data, folder)


def budget(scenarios, preset, controllers, seeds, out=None, jobs=0, overlays=None, set=None,
           resume=False, restart=False):
    """budget(scenarios, preset, controllers, seeds, out=None, jobs=0, overlays=[], set={},
    resume=False, restart=False) -> Study

    The error budget of a print, as `ppfc-sim budget SCENARIO... --preset P --controllers C,...
    --seeds N --out DIR`: one run per error source (none, calibration, each section of the
    preset, all), controller and seed, on jobs cores (0: all), the GIL released. Study.table is
    budget.csv; the folder also holds budget.md, summary.md, budget.png and runs/.
    """
    folder = _folder(out, "budget")
    data = _core._budget(_paths(scenarios), _os.fspath(preset), list(controllers), seeds, folder,
                         jobs, resume, restart, _paths(overlays), _assignments(set))
    return Study(data, folder)
