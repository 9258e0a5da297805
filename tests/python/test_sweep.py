"""ppfc.sweep is ppfc-sim sweep: the same trials from the same engine."""

import csv
import json
import math
import os

import numpy as np

import ppfc
from conftest import scenario, sim

SWEEP = scenario("sweeps/calibration.yaml")
SMALL = ["path.area_mm2=16"]


def test_sweep_gives_the_command_lines_trials(tmp_path):
    cli = str(tmp_path / "cli")
    sim("sweep", SWEEP, "--out", cli, "--trials", "2", "--jobs", "2", "--quiet",
        "--set", SMALL[0])
    study = ppfc.sweep(SWEEP, out=tmp_path / "py", trials=2, jobs=2, set=SMALL)
    assert study.runs == 2 and study.failures == 0 and len(study.trials) == 2
    with open(os.path.join(cli, "trials.csv")) as f:
        rows = list(csv.DictReader(f))
    machine = {m["name"] for m in ppfc.metrics() if m["machine_dependent"]}
    compared = 0
    for name in study.trials.dtype.names:
        if name in machine:
            continue
        for i, row in enumerate(rows):
            ours = study.trials[name][i]
            if study.trials[name].dtype.kind == "f":
                theirs = float(row[name])
                assert ours == theirs or (math.isnan(ours) and math.isnan(theirs)), name
            else:
                assert str(ours) == row[name], name
            compared += 1
    assert compared > 100
    with open(os.path.join(cli, "summary.json")) as f:
        assert set(json.load(f)) == set(study.summary)
    assert np.all(study.trials["outcome"] == "completed")


def test_a_sweep_without_a_folder_gets_one(tmp_path):
    study = ppfc.sweep(SWEEP, trials=1, jobs=1, set=SMALL)
    assert os.path.isfile(os.path.join(study.folder, "trials.csv"))
    assert len(study.trials) == 1
