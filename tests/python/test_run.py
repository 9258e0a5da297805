"""ppfc.run and ppfc.load_run against what ppfc-sim run writes."""

import csv
import json
import math
import os
import struct

import numpy as np
import pytest

import ppfc
from conftest import scenario, sim

# metrics.json's fields that are not metrics (the run's record)
RECORD = ("outcome", "seed", "scenario", "scenario_hash")


def same_bits(a, b):
    """a and b the same double, bit for bit (a JSON null is NaN)."""
    a = math.nan if a is None else a
    b = math.nan if b is None else b
    return struct.pack("<d", float(a)) == struct.pack("<d", float(b)) or (
        math.isnan(a) and math.isnan(b))


def machine_dependent():
    return {m["name"] for m in ppfc.metrics() if m["machine_dependent"]}


def assert_metrics_equal(run, metrics_json):
    machine = machine_dependent()
    compared = 0
    for name, value in metrics_json.items():
        if name in RECORD or name in machine:
            continue
        assert name in run.metrics, name
        assert same_bits(run.metrics[name], value), (name, run.metrics[name], value)
        compared += 1
    assert set(run.metrics) == set(metrics_json) - set(RECORD)
    assert run.outcome == metrics_json["outcome"]
    assert run.seed == metrics_json["seed"]
    assert run.scenario == metrics_json["scenario"]
    assert run.scenario_hash == metrics_json["scenario_hash"]
    return compared


def read_csv(file):
    with open(file) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_table_is_csv(table, file):
    """Every row and column of the CSV file in table, each number the same double."""
    header, rows = read_csv(file)
    assert list(table.dtype.names) == header
    assert len(table) == len(rows)
    # a column of numbers is float64, one of other text str (trace.csv's status)
    assert {table[n].dtype.kind for n in header} <= {"f", "U"}
    for j, name in enumerate(header):
        column = table[name]
        if column.dtype.kind == "U":
            assert list(column) == [r[j] for r in rows], name
        elif column.dtype.kind == "b":
            assert list(column) == [r[j] == "1" for r in rows], name
        elif column.dtype.kind == "i":
            assert list(column) == [int(r[j]) for r in rows], name
        else:
            expected = np.array([float(r[j]) for r in rows])
            assert np.array_equal(column, expected, equal_nan=True), name


def test_nominal_run_equals_the_command_line_bit_for_bit(tmp_path):
    out = str(tmp_path / "cli")
    sim("run", scenario("nominal.yaml"), "--out", out, "--quiet")
    with open(os.path.join(out, "metrics.json")) as f:
        cli = json.load(f)
    run = ppfc.run(scenario("nominal.yaml"))
    assert run.completed()
    compared = assert_metrics_equal(run, cli)
    assert compared >= 40
    print("nominal: %d metrics bit for bit, tracking rms %.17g mm" % (
        compared, run.metrics["tracking_rms_mm"]))


def test_trace_path_and_deposit_have_the_rows_and_columns_of_their_csv(tmp_path):
    run = ppfc.run(scenario("short.yaml"), out=tmp_path / "short")
    assert run.folder == str(tmp_path / "short")
    assert len(run.trace) > 100
    assert_table_is_csv(run.trace, tmp_path / "short" / "trace.csv")
    assert_table_is_csv(run.path, tmp_path / "short" / "path.csv")
    # deposit.csv is written at 17 digits: the same doubles
    assert_table_is_csv(run.deposit, tmp_path / "short" / "deposit.csv")
    with open(tmp_path / "short" / "metrics.json") as f:
        assert_metrics_equal(run, json.load(f))


def test_a_run_without_a_folder_is_the_run_with_one(tmp_path, cli_short):
    run = ppfc.run(scenario("short.yaml"))
    assert run.folder is None
    loaded = ppfc.load_run(cli_short)
    for table in ("trace", "printed", "path", "deposit"):
        a, b = getattr(run, table), getattr(loaded, table)
        assert a.dtype.names == b.dtype.names
        for name in a.dtype.names:
            if name in ("solve_us", "feedback_us"):  # the wall clock's
                continue
            if a[name].dtype.kind == "f":
                assert np.array_equal(a[name], b[name], equal_nan=True), (table, name)
            else:
                assert list(a[name]) == list(b[name]), (table, name)


def test_load_run_reads_a_folder_the_command_line_wrote(cli_short):
    run = ppfc.load_run(cli_short)
    assert run.folder == cli_short
    with open(os.path.join(cli_short, "metrics.json")) as f:
        cli = json.load(f)
    # the machine's timings too: they are the file's
    for name, value in cli.items():
        if name not in RECORD:
            assert same_bits(run.metrics[name], value), name
    assert_metrics_equal(run, cli)
    assert_table_is_csv(run.trace, os.path.join(cli_short, "trace.csv"))
    assert_table_is_csv(run.path, os.path.join(cli_short, "path.csv"))
    assert_table_is_csv(run.deposit, os.path.join(cli_short, "deposit.csv"))
    assert_table_is_csv(run.printed, os.path.join(cli_short, "printed.csv"))
    with open(os.path.join(cli_short, "scenario.yaml")) as f:
        assert run.scenario_yaml == f.read()
    with open(os.path.join(cli_short, "registration.json")) as f:
        registration = json.load(f)
    with open(os.path.join(cli_short, "run.json")) as f:
        constants = json.load(f)
    assert np.array_equal(run.registration, np.array(registration["desired_to_printed"]))
    assert run.registration.shape == (4, 4) and run.registration[3, 3] == 1.0
    assert (run.dof, run.target_height, run.path_speed) == (
        constants["dof"], constants["target_height_m"], constants["path_speed_m_s"])
    assert run.trace.dtype.names[1:8] == tuple("q%d" % j for j in range(1, 8))


def test_metrics_are_typed_by_the_metric_list(cli_short):
    run = ppfc.load_run(cli_short)
    types = {m["name"]: m["type"] for m in ppfc.metrics()}
    assert set(types) == set(run.metrics)
    for name, value in run.metrics.items():
        assert isinstance(value, float if types[name] == "double" else int), name


def test_overlays_set_and_seed_compose_as_on_the_command_line(tmp_path):
    args = ["--overlay", scenario("tuned/plus.yaml"), "--set", "path.pattern=spiral",
            "--set", "seed=5"]
    out = str(tmp_path / "cli")
    sim("run", scenario("short.yaml"), *args, "--out", out, "--quiet")
    run = ppfc.run(scenario("short.yaml"), overlays=[scenario("tuned/plus.yaml")],
                   set={"path.pattern": "spiral"}, seed=5)
    with open(os.path.join(out, "metrics.json")) as f:
        cli = json.load(f)
    assert_metrics_equal(run, cli)
    assert run.seed == 5
    assert "projection: task" in run.scenario_yaml


def test_trace_goes_into_pandas_as_it_is(cli_short):
    pandas = pytest.importorskip("pandas")
    run = ppfc.load_run(cli_short)
    frame = pandas.DataFrame(run.trace)
    assert list(frame.columns) == list(run.trace.dtype.names)
    assert len(frame) == len(run.trace)
    assert frame["px"].iloc[-1] == run.trace["px"][-1]


def test_load_run_of_a_folder_without_metrics_names_the_file(tmp_path):
    with pytest.raises(ppfc.Error, match="metrics.json"):
        ppfc.load_run(tmp_path)
