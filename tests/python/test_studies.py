"""ppfc.compare and ppfc.budget are ppfc-sim compare and budget: the same runs from the same
engine, their journal as the table (short runs: short.yaml on a 16 mm^2 patch)."""

import csv
import math
import os

import pytest

import ppfc
from conftest import scenario, sim

SMALL = "path.area_mm2=16"


def assert_table_is_the_journal(study, journal):
    """Every row of the command line's journal in the study's table, timings aside."""
    with open(journal) as f:
        rows = list(csv.DictReader(f))
    assert list(study.table.dtype.names) == list(rows[0])
    assert len(study.table) == len(rows)
    machine = {m["name"] for m in ppfc.metrics() if m["machine_dependent"]}
    compared = 0
    for name in study.table.dtype.names:
        if name in machine or name == "run_dir":
            continue
        for i, row in enumerate(rows):
            ours = study.table[name][i]
            if study.table[name].dtype.kind == "f":
                theirs = float(row[name]) if row[name] != "" else math.nan
                assert ours == theirs or (math.isnan(ours) and math.isnan(theirs)), (name, i)
            else:
                assert str(ours) == row[name], (name, i)
            compared += 1
    return compared


def test_compare_gives_the_command_lines_runs(tmp_path):
    cli = str(tmp_path / "cli")
    sim("compare", scenario("short.yaml"), "--controllers", "paper,clik", "--seeds", "1",
        "--jobs", "2", "--out", cli, "--quiet", "--set", SMALL)
    study = ppfc.compare([scenario("short.yaml")], ["paper", "clik"], seeds=1, jobs=2,
                         out=tmp_path / "py", set=[SMALL])
    assert study.runs == 2 and study.skipped == 0 and len(study.table) == 2
    assert list(study.table["controller"]) == ["paper", "clik"]
    assert assert_table_is_the_journal(study, os.path.join(cli, "compare.csv")) >= 2 * 40
    assert os.path.isfile(os.path.join(study.folder, "compare.md"))
    assert study.summary_md and "paper" in study.summary_md
    # the same folder again: the study engine's rule, refused without resume
    with pytest.raises(ppfc.Error, match="resume"):
        ppfc.compare([scenario("short.yaml")], ["paper", "clik"], seeds=1, out=study.folder,
                     set=[SMALL])
    again = ppfc.compare([scenario("short.yaml")], ["paper", "clik"], seeds=1, out=study.folder,
                         set=[SMALL], resume=True)
    assert again.runs == 0 and again.skipped == 2


def test_budget_gives_the_command_lines_runs(tmp_path):
    preset = tmp_path / "preset.yaml"
    preset.write_text("rangefinder:\n  noise_std_mm: 0.02\n")
    cli = str(tmp_path / "cli")
    sim("budget", scenario("short.yaml"), "--preset", str(preset), "--controllers", "paper",
        "--seeds", "1", "--jobs", "2", "--out", cli, "--quiet", "--set", SMALL)
    study = ppfc.budget([scenario("short.yaml")], preset, ["paper"], seeds=1, jobs=2,
                        out=tmp_path / "py", set={"path.area_mm2": 16})
    assert list(study.table["source"]) == ["none", "calibration", "rangefinder", "all"]
    assert assert_table_is_the_journal(study, os.path.join(cli, "budget.csv")) >= 4 * 40


def test_a_bad_controller_is_refused_before_any_run(tmp_path):
    with pytest.raises(ppfc.Error, match="no_such"):
        ppfc.compare([scenario("short.yaml")], ["no_such"], seeds=1, out=tmp_path / "c")
    assert not os.path.exists(tmp_path / "c" / "compare.csv")
