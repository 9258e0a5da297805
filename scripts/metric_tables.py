#!/usr/bin/python3
"""Writes the metric tables of README.md and docs/usage.md from the registry.

    scripts/metric_tables.py [--check] [--sim PPFC_SIM]

Each document holds its table between the lines `<!-- metrics:begin -->` and
`<!-- metrics:end -->`: README.md `ppfc-sim metrics --markdown` (a row per
family of metrics), docs/usage.md `ppfc-sim metrics --markdown --full` (a row
per metric with its direction and gate tolerance). Without --check the
tables are rewritten in place; with --check nothing is written and the exit
code is 1 when a document differs from its table (ctest's metric_tables), 2
when a document has no markers or ppfc-sim cannot be run. The binary: --sim,
else PPFC_SIM, else $PPFC_BUILD_DIR/app/ppfc-sim, else build/app/ppfc-sim.
"""
import argparse
import os
import subprocess
import sys

import ppfc_metrics

BEGIN = "<!-- metrics:begin -->\n"
END = "<!-- metrics:end -->\n"
DOCUMENTS = [("README.md", ["--markdown"]), (os.path.join("docs", "usage.md"),
                                             ["--markdown", "--full"])]


def table(sim, options):
    r = subprocess.run([sim, "metrics"] + options, stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        print("metric_tables.py: %s metrics %s failed (exit %d): %s"
              % (sim, " ".join(options), r.returncode, r.stderr.strip()), file=sys.stderr)
        sys.exit(2)
    return r.stdout


def with_table(path, text, generated):
    """the document's text with its table replaced (a blank line before the end
    marker, so that Markdown ends the table there)"""
    begin, end = text.find(BEGIN), text.find(END)
    if begin < 0 or end < begin:
        print("metric_tables.py: %s: expected the lines %s and %s around its metric table"
              % (path, BEGIN.strip(), END.strip()), file=sys.stderr)
        sys.exit(2)
    return text[:begin + len(BEGIN)] + generated + "\n" + text[end:]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--check", action="store_true", help="only compare; exit 1 on a difference")
    p.add_argument("--sim", help="the ppfc-sim binary whose registry to print")
    a = p.parse_args()
    sim = ppfc_metrics.sim_path(a.sim)
    ppfc_metrics.registry(sim)  # a clear message when ppfc-sim is missing
    differ = []
    for name, options in DOCUMENTS:
        path = os.path.join(ppfc_metrics.ROOT, name)
        with open(path) as f:
            text = f.read()
        wanted = with_table(path, text, table(sim, options))
        if wanted == text:
            print("%s: the metric table is the registry's" % name)
        elif a.check:
            differ.append(name)
            print("%s: the metric table differs from `ppfc-sim metrics %s`"
                  % (name, " ".join(options)), file=sys.stderr)
        else:
            with open(path, "w") as f:
                f.write(wanted)
            print("%s: metric table rewritten" % name)
    if differ:
        print("regenerate with: scripts/metric_tables.py (after building ppfc-sim)",
              file=sys.stderr)
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
