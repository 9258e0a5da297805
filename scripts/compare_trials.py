#!/usr/bin/env python3
"""Compares two sweeps' trials.csv row for row, leaving out the timing columns.

    scripts/compare_trials.py EXPECTED.csv ACTUAL.csv [--label TEXT] [--sim PPFC_SIM]

The timing columns (wall time, real-time factor, solve times, overruns,
timing_*) depend on the machine and its load; the same set as ppfc-sim merge
ignores, machine_dependent in `ppfc-sim metrics --json` (--sim, else PPFC_SIM,
else $PPFC_BUILD_DIR/app/ppfc-sim, else build/app/ppfc-sim). Every other
column must be the same, in the same order, with the same rows in the same
order; a column that only ACTUAL has is listed as new, not compared (a new
metric adds a column), one that only EXPECTED has is a difference. Prints one
line, "LABEL: N and M rows, K columns compared: identical" (with "; new: ..."
when ACTUAL has new columns, or DIFFERENT with the first difference), and
exits 0 if identical, 1 if not, 2 if a file or ppfc-sim cannot be read.
"""
import argparse
import csv
import sys

import ppfc_metrics


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(path + " is empty (no header)")
    return rows[0], rows[1:]


def first_difference(header_a, rows_a, header_b, rows_b, timing):
    """None if the two files agree outside the timing columns and the columns
    only the second has, else why not."""
    new = set(header_b) - set(header_a)
    cols_a = [c for c in header_a if c not in timing]
    cols_b = [c for c in header_b if c not in timing and c not in new]
    if cols_a != cols_b:
        return "the columns differ: %s" % sorted(set(cols_a) ^ set(cols_b))
    if len(rows_a) != len(rows_b):
        return "%d rows against %d" % (len(rows_a), len(rows_b))
    ia = [header_a.index(c) for c in cols_a]
    ib = [header_b.index(c) for c in cols_b]
    for n, (x, y) in enumerate(zip(rows_a, rows_b)):
        if len(x) != len(header_a) or len(y) != len(header_b):
            return "row %d has %d and %d cells" % (n + 1, len(x), len(y))
        for c, i, j in zip(cols_a, ia, ib):
            if x[i] != y[j]:
                return "row %d (trial %s), column %s: %r against %r" % (
                    n + 1, x[0], c, x[i], y[j])
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("expected")
    p.add_argument("actual")
    p.add_argument("--label", default="single run and merged shards")
    p.add_argument("--sim", help="the ppfc-sim binary whose metric registry to read")
    a = p.parse_args()
    timing = ppfc_metrics.machine_dependent(a.sim)
    try:
        header_a, rows_a = read(a.expected)
        header_b, rows_b = read(a.actual)
    except (OSError, ValueError) as e:
        print("%s: cannot compare: %s" % (a.label, e), file=sys.stderr)
        return 2
    why = first_difference(header_a, rows_a, header_b, rows_b, timing)
    compared = sum(c not in timing for c in header_a)
    new = [c for c in header_b if c not in header_a]
    print("%s: %d and %d rows, %d columns compared: %s%s"
          % (a.label, len(rows_a), len(rows_b), compared,
             "identical" if why is None else "DIFFERENT (%s)" % why,
             "; new: " + ", ".join(new) if new else ""))
    return 0 if why is None else 1


if __name__ == "__main__":
    sys.exit(main())
