"""Bad input raises ppfc.ScenarioError with the command line's message and its parts."""

import os

import pytest

import ppfc
from conftest import scenario, sim


def cli_message(*args):
    """The message ppfc-sim prints for bad input (exit 2), without its 'ppfc-sim: ' prefix."""
    p = sim(*args, check=False)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("ppfc-sim: "), line
    return line[len("ppfc-sim: "):]


def write(path, text):
    path.write_text(text)
    return str(path)


def test_a_bad_value_names_file_line_column_key_expected_and_found(tmp_path):
    bad = write(tmp_path / "bad.yaml", "name: bad\npath:\n  pattern: hexagon\n")
    with pytest.raises(ppfc.ScenarioError) as caught:
        ppfc.run(bad)
    e = caught.value
    assert str(e) == cli_message("run", bad, "--out", str(tmp_path / "out"), "--quiet")
    assert e.file == bad
    assert (e.line, e.column) == (3, 12)
    assert e.key == "path.pattern"
    assert "expected one of" in e.detail and "'hexagon'" in e.detail
    assert str(e).startswith("%s:3:12: key 'path.pattern': expected" % bad)
    assert not os.path.exists(tmp_path / "out")


def test_an_unknown_key_is_refused_where_it_stands(tmp_path):
    bad = write(tmp_path / "typo.yaml", "controller:\n  k_dd: 3\n")
    with pytest.raises(ppfc.ScenarioError) as caught:
        ppfc.run(bad)
    assert str(caught.value) == cli_message("validate", bad)
    assert caught.value.line == 2 and caught.value.key == "controller.k_dd"


def test_a_bad_set_names_the_key_and_set(tmp_path):
    with pytest.raises(ppfc.ScenarioError) as caught:
        ppfc.run(scenario("short.yaml"), set={"path.speed_mm_s": "fast"})
    e = caught.value
    assert str(e) == cli_message("validate", scenario("short.yaml"), "--set",
                                 "path.speed_mm_s=fast")
    assert e.key == "path.speed_mm_s" and e.file == "--set" and "'fast'" in e.detail


def test_a_yaml_syntax_error_names_its_line(tmp_path):
    bad = write(tmp_path / "syntax.yaml", "path:\n  pattern: [raster\n")
    with pytest.raises(ppfc.ScenarioError) as caught:
        ppfc.run(bad)
    assert str(caught.value) == cli_message("validate", bad)
    assert caught.value.file == bad and caught.value.line > 0


def test_a_missing_scenario_file_is_named(tmp_path):
    missing = str(tmp_path / "none.yaml")
    with pytest.raises(ppfc.Error) as caught:
        ppfc.run(missing)
    assert str(caught.value) == cli_message("validate", missing)
    assert missing in str(caught.value)


def test_a_bad_sweep_file_names_its_line(tmp_path):
    bad = write(tmp_path / "sweep.yaml",
                "name: s\nbase: %s\nparameters:\n  path.speed_mm_s: {distribution: cauchy}\n"
                % scenario("short.yaml"))
    with pytest.raises(ppfc.ScenarioError) as caught:
        ppfc.sweep(bad, out=tmp_path / "out")
    assert str(caught.value) == cli_message("sweep", bad, "--out", str(tmp_path / "cli"))
    assert caught.value.line == 4


def test_the_error_types_nest():
    assert issubclass(ppfc.ScenarioError, ppfc.Error)
    assert issubclass(ppfc.Error, RuntimeError)
