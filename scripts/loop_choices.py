#!/usr/bin/python3
"""The closed loop's open choices, each on the same scenario, side by side.

    scripts/loop_choices.py [OUT_DIR] [--scenario FILE] [--jobs J]

Runs `ppfc-sim run` once per row (the scenario with one or two `--set`
overrides) into OUT_DIR/<row>/ (default runs/loop_choices) and prints a
Markdown table of the metrics that show whether the loop holds: tracking
(printed tool path against the achievable one), the paper's position measure
with its calibration floor, the angle and layer-height errors, the speed
along the path, the travel backwards, the coverage, and how far Algorithm 1's
segment ran ahead of the tool (the largest -lambda of trace.csv: the tool
behind the start of the segment the controller works on).

The rows are the choices the paper leaves open (docs/closed-loop.md): the u_0
of the next OCP, the velocity (b) integrates from, the robot's joint velocity
interface (bandwidth, friction compensation, latency), and a kinematic plant
that follows every command exactly. Needs only Debian's python3.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ROWS = [
    ("u0 = optimiser's u_1", ["controller.previous_input=optimizer"]),
    ("u0 = whole command's", ["controller.previous_input=commanded"]),
    ("u0 = applied after (c) (default)", []),
    ("(b) from the previous command", ["controller.integration=previous_command"]),
    ("kinematic plant", ["sim.plant=kinematic"]),
    ("joint loop 5 Hz", ["sim.joint_bandwidth_hz=5"]),
    ("joint loop 5 Hz, no friction compensation",
     ["sim.joint_bandwidth_hz=5", "sim.friction_compensation=0"]),
    ("joint loop 10 Hz, no friction compensation", ["sim.friction_compensation=0"]),
    ("joint loop 30 Hz", ["sim.joint_bandwidth_hz=30"]),
    ("joint loop 100 Hz", ["sim.joint_bandwidth_hz=100"]),
    ("latency 1 ms", ["sim.command_latency_ms=1"]),
    ("latency 3 ms", ["sim.command_latency_ms=3"]),
    ("latency 5 ms", ["sim.command_latency_ms=5"]),
]


def slug(name):
    return "".join(c if c.isalnum() else "_" for c in name).strip("_")


def lead_of_algorithm_1(trace_file):
    """largest distance (mm) of the tool behind the start of its segment while printing"""
    worst = 0.0
    with open(trace_file) as f:
        for row in csv.DictReader(f):
            if row["extruding"] == "1":
                worst = max(worst, -float(row["lambda"]) * 1e3)
    return worst


def run(sim, scenario, out, name, sets):
    folder = os.path.join(out, slug(name))
    args = [sim, "run", scenario, "--out", folder, "--quiet"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    metrics_file = os.path.join(folder, "metrics.json")
    if not os.path.exists(metrics_file):
        return name, None, 0.0
    with open(metrics_file) as f:
        metrics = json.load(f)
    return name, metrics, lead_of_algorithm_1(os.path.join(folder, "trace.csv"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", nargs="?", default=os.path.join(ROOT, "runs", "loop_choices"))
    parser.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "nominal.yaml"))
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--set", action="append", default=[],
                        help="an override for every row, e.g. seed=5")
    a = parser.parse_args()
    sim = os.path.join(os.environ.get("PPFC_BUILD_DIR", os.path.join(ROOT, "build")), "app",
                       "ppfc-sim")
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda r: run(sim, a.scenario, a.out, r[0], a.set + r[1]), ROWS))
    print("| choice | outcome | tracking rms / max, mm | position rms (floor), mm | angle rms, deg "
          "| layer rms, mm | speed p50 / p95 / max, mm/s | backtrack, mm | coverage "
          "| tool behind its segment, mm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, m, lead in results:
        if m is None:
            print("| %s | refused or crashed | | | | | | | | |" % name)
            continue
        print("| %s | %s | %.3f / %.2f | %.3f (%.3f) | %.3f | %.4f | %.1f / %.1f / %.1f | %.2f | %.3f "
              "| %.2f |" % (
                  name, m["outcome"], m["tracking_rms_mm"], m["tracking_max_mm"],
                  m["position_rms_mm"], m["position_floor_rms_mm"], m["angle_rms_deg"],
                  m["layer_height_rms_error_mm"], m["speed_along_path_p50_mm_s"],
                  m["speed_along_path_p95_mm_s"], m["speed_along_path_max_mm_s"],
                  m["backtrack_mm"], m["path_coverage"], lead))
    return 0


if __name__ == "__main__":
    sys.exit(main())
