"""keys() and metrics() are the command line's schema and registry."""

import json
import os

import ppfc
from conftest import sim


def test_metrics_is_ppfc_sim_metrics_json():
    cli = json.loads(sim("metrics", "--json").stdout)["metrics"]
    ours = ppfc.metrics()
    assert [m["name"] for m in ours] == [m["name"] for m in cli]
    for a, b in zip(ours, cli):
        assert a["unit"] == b["unit"] and a["better"] == b["better"], a["name"]
        assert a["machine_dependent"] == b["machine_dependent"], a["name"]
        assert a["label"] == b["label"] and a["description"] == b["description"], a["name"]
        assert a["gate_relative"] == b["gate"]["relative"], a["name"]
        assert a["gate_floor"] == b["gate"]["floor"], a["name"]
        assert a["type"] in ("double", "int", "long")


def test_metric_names_are_the_keys_of_metrics_json(cli_short):
    with open(os.path.join(cli_short, "metrics.json")) as f:
        keys = list(json.load(f))
    record = ["outcome", "seed", "scenario", "scenario_hash"]
    # metrics.json's keys are sorted; the registry keeps the list's order
    names = ppfc.metric_names()
    assert len(set(names)) == len(names)
    assert set(names) == {k for k in keys if k not in record}


def test_keys_is_ppfc_sim_keys():
    text = sim("keys").stdout
    keys = ppfc.keys()
    assert len(keys) > 100
    listed = [line.split(" (")[0].strip() for line in text.splitlines()
              if line.startswith("  ") and not line.startswith("      ")]
    assert [k["key"] for k in keys] == listed
    speed = next(k for k in keys if k["key"] == "path.speed_mm_s")
    assert speed["unit"] == "mm/s" and float(speed["default"]) == 6.0


def test_outcomes_name_every_ending():
    names = [o[0] for o in ppfc.outcomes()]
    assert names[0] == "completed" and "lost_path" in names


def test_data_dir_holds_the_scenarios():
    assert os.path.isfile(os.path.join(ppfc.data_dir(), "scenarios", "nominal.yaml"))
