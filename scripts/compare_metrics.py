#!/usr/bin/python3
"""Every shipped scenario's metrics.json, before and after a change.

    scripts/compare_metrics.py run OUT_DIR [--jobs J]
        runs each shipped scenario (scenarios/*.yaml, scenarios/regression/,
        scenarios/faults/) with `ppfc-sim run` into OUT_DIR/<file stem>/
    scripts/compare_metrics.py compare BEFORE_DIR AFTER_DIR [--rel 1e-6]
        compares the two folders' metrics.json, scenario by scenario and key
        by key; exit 1 on any difference beyond the tolerance

A refactoring that changes no behaviour leaves every metric equal, bit for
bit or within --rel where it reorders floating-point arithmetic. The clock's
metrics (machine_dependent in `ppfc-sim metrics --json`: wall time, real-time
factor, solve times, overruns, timing_*) are not compared, nor is a run that
cuts solves by the wall clock (faults/time_limit.yaml). A metric that only AFTER has is listed as new, not
as a difference (a new model adds metrics); one that only BEFORE has is a
difference. So is a scenario: one that only AFTER ran (a new shipped
scenario) is listed as new. scenario_hash names the settings, so it changes whenever the
schema gains a key: it is reported, not compared. Needs only Debian's python3
and the built ppfc-sim (PPFC_SIM, else $PPFC_BUILD_DIR/app/ppfc-sim, else
build/app/ppfc-sim).
"""
import argparse
import concurrent.futures
import glob
import json
import math
import os
import subprocess
import sys

import ppfc_metrics

ROOT = ppfc_metrics.ROOT
WALL_CLOCK_SCENARIOS = {"faults_time_limit"}
IDENTITY = {"scenario_hash"}


def scenarios():
    files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml")))
    for sub in ("regression", "faults"):
        files += sorted(glob.glob(os.path.join(ROOT, "scenarios", sub, "*.yaml")))
    files = [f for f in files if os.path.basename(f) != "baselines.yaml"]
    out = []
    for f in files:
        parent = os.path.basename(os.path.dirname(f))
        stem = os.path.splitext(os.path.basename(f))[0]
        out.append((stem if parent == "scenarios" else parent + "_" + stem, f))
    return out


def run(out_dir, jobs):
    sim = ppfc_metrics.sim_path()

    def one(item):
        name, file = item
        folder = os.path.join(out_dir, name)
        r = subprocess.run([sim, "run", file, "--out", folder, "--quiet"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # a scenario refused before the run (exit 2) has no metrics: keep its message
        if r.returncode == 2:
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "refused.txt"), "w") as f:
                f.write(r.stderr)
        return name, r.returncode

    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for name, code in pool.map(one, scenarios()):
            print("%-28s exit %d" % (name, code))
    return 0


def same(a, b, rel):
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if a == b or (math.isnan(a) and math.isnan(b)):
            return True
        return abs(a - b) <= rel * max(abs(a), abs(b))
    return a == b


def compare(before, after, rel):
    clock = ppfc_metrics.machine_dependent().__contains__  # never compared
    differences = 0
    for name, _ in scenarios():
        if name in WALL_CLOCK_SCENARIOS:
            print("%-28s skipped (wall-clock cut)" % name)
            continue
        files = [os.path.join(d, name, "metrics.json") for d in (before, after)]
        refused = [os.path.join(d, name, "refused.txt") for d in (before, after)]
        if not os.path.exists(files[0]) and not os.path.exists(files[1]):
            both = all(os.path.exists(r) for r in refused)
            print("%-28s %s" % (name, "refused in both" if both else "MISSING in both"))
            differences += 0 if both else 1
            continue
        if not os.path.exists(files[0]) and not os.path.exists(refused[0]) and os.path.exists(files[1]):
            print("%-28s new (only AFTER has it)" % name)
            continue
        if not all(os.path.exists(f) for f in files):
            print("%-28s MISSING in one" % name)
            differences += 1
            continue
        a, b = [json.load(open(f)) for f in files]
        new = sorted(k for k in set(b) - set(a) if not clock(k))
        compared = [k for k in sorted(a) if not clock(k) and k not in IDENTITY]
        bad = [k for k in compared if not same(a.get(k), b.get(k), rel)]
        notes = []
        if new:
            notes.append("%d new: %s" % (len(new), ", ".join(new)))
        if any(a.get(k) != b.get(k) for k in IDENTITY):
            notes.append("scenario_hash changed")
        tail = ("; " + "; ".join(notes)) if notes else ""
        if bad:
            differences += 1
            print("%-28s DIFFERENT: %s%s" % (name, ", ".join(
                "%s %r -> %r" % (k, a.get(k), b.get(k)) for k in bad[:6]), tail))
        else:
            inexact = [k for k in compared if a.get(k) != b.get(k)]
            print("%-28s same (%d metrics, %s)%s" % (
                name, len(compared), "bit for bit" if not inexact else
                "%d within --rel: %s" % (len(inexact), ", ".join(inexact[:4])), tail))
    print("%d scenario(s) differ" % differences)
    return 1 if differences else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("out")
    r.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    c = sub.add_parser("compare")
    c.add_argument("before")
    c.add_argument("after")
    c.add_argument("--rel", type=float, default=1e-6)
    a = parser.parse_args()
    if a.command == "run":
        return run(a.out, a.jobs)
    return compare(a.before, a.after, a.rel)


if __name__ == "__main__":
    sys.exit(main())
