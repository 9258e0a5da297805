"""The metric registry of ppfc-sim, as `ppfc-sim metrics --json` gives it.

The scripts that compare or print metrics read each metric's unit, direction,
gate tolerance, machine dependence and text from here instead of a list of
their own (app/metrics/metric_list.hpp is the one table). The binary is
PPFC_SIM, else $PPFC_BUILD_DIR/app/ppfc-sim, else build/app/ppfc-sim in this
checkout; a script may pass its own path (an option) first.
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def sim_path(explicit=None):
    """the ppfc-sim binary: explicit, else PPFC_SIM, else the build folder's"""
    if explicit:
        return explicit
    if os.environ.get("PPFC_SIM"):
        return os.environ["PPFC_SIM"]
    build = os.environ.get("PPFC_BUILD_DIR", os.path.join(ROOT, "build"))
    return os.path.join(build, "app", "ppfc-sim")


def registry(sim=None):
    """the registry's entries in its order: dicts with name, unit, better,
    machine_dependent, gate {relative, floor}, label and description. Exits
    with code 2 and a message naming what to build when ppfc-sim is missing."""
    path = sim_path(sim)
    script = os.path.basename(sys.argv[0]) or "ppfc_metrics"
    if not os.access(path, os.X_OK):
        print("%s: the metric registry comes from `ppfc-sim metrics --json`, and %s is not an "
              "executable: build it (cmake --build build --target ppfc-sim) or name it with "
              "PPFC_SIM=/path/to/ppfc-sim" % (script, path), file=sys.stderr)
        sys.exit(2)
    r = subprocess.run([path, "metrics", "--json"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        print("%s: %s metrics --json failed (exit %d): %s"
              % (script, path, r.returncode, r.stderr.strip()), file=sys.stderr)
        sys.exit(2)
    return json.loads(r.stdout)["metrics"]


def machine_dependent(sim=None):
    """the names of the metrics that depend on the machine (wall-clock timings)"""
    return {m["name"] for m in registry(sim) if m["machine_dependent"]}
