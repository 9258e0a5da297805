"""Shared set-up of the Python tests: where the tree and the tools are, and the command line's
own run of a scenario, which the module's results are held against."""

import os
import subprocess

import pytest

SOURCE = os.environ.get("PPFC_SOURCE_DIR",
                        os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
SIM = os.environ.get("PPFC_SIM", os.path.join(SOURCE, "build", "app", "ppfc-sim"))


def scenario(name):
    return os.path.join(SOURCE, "scenarios", name)


def sim(*args, check=True):
    """ppfc-sim ARGS: its exit code, stdout and stderr."""
    p = subprocess.run([SIM, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("ppfc-sim %s exited %d: %s" % (" ".join(args), p.returncode,
                                                             p.stderr[-2000:]))
    return p


@pytest.fixture(scope="session")
def cli_short(tmp_path_factory):
    """ppfc-sim run scenarios/short.yaml --out DIR: the command line's run folder."""
    out = str(tmp_path_factory.mktemp("cli") / "short")
    sim("run", scenario("short.yaml"), "--out", out, "--quiet")
    return out
