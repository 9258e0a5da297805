#!/usr/bin/python3
"""The include rule of docs/architecture.md: a folder includes only itself and
folders on layers below it.

    scripts/check_layers.py [ROOT]      # exit 1 and one line per broken include
    scripts/check_layers.py --self-test # a deliberate upward include must be refused

ctest runs both (include_layers, include_layers_refuse_an_upward_include).
Needs only python3.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

# bottom to top; folders on one layer do not include each other
LAYERS = [
    ["ppfc"],                      # controller/: the PPFC library
    ["common"],                    # app/common: utilities
    ["yaml"],                      # app/yaml: hostile YAML, read safely
    ["sim", "metrics"],            # the MuJoCo plant; the metrics of a trace
    ["surface"],                   # skins, meshes, paths on them, with their parameters
    ["scenario"],                  # the scenario schema, loader and checks
    ["deposit"],                   # the bead as a surface over the skin; layers; the fill error
    ["folder"],                    # the run folder: its one writer and its one reader
    ["run"],                       # one closed-loop run
    ["render"],                    # pictures of a run; the off-screen context and the PNG writer
    ["report"],                    # plain tables, their Markdown and pictures of 2-D figures
    ["study"],                     # the study engine: jobs on all cores, typed rows, the journal
    ["sweep", "check", "compare", "tune"],  # one folder per subcommand: sweep (and merge), the
                                   # gate, controllers side by side, tuning
    ["budget"],                    # the error budget: compare's runs once per error source
    ["view"],                      # a print in a window (GLFW), replayed or live: on render and run
    ["cli"],                       # app/cli: one struct per subcommand
    ["main"],                      # app/main.cpp: the command line
]
LAYER = {folder: i for i, layer in enumerate(LAYERS) for folder in layer}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')


def folder_of(root, path):
    rel = os.path.relpath(path, root).split(os.sep)
    if rel[0] == "controller":
        return "ppfc"
    if rel[0] == "app":
        return "main" if len(rel) == 2 else rel[1]
    return None


def broken_includes(root):
    out = []
    for top in ("controller", "app"):
        for d, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(d, name)
                here = folder_of(root, path)
                if here not in LAYER:
                    out.append("%s: folder '%s' is on no layer of scripts/check_layers.py"
                               % (os.path.relpath(path, root), here))
                    continue
                with open(path) as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        there = m.group(1)
                        if there == here:
                            continue
                        if there not in LAYER:
                            out.append("%s:%d: includes '%s/', a folder on no layer"
                                       % (os.path.relpath(path, root), number, there))
                        elif LAYER[there] >= LAYER[here]:
                            out.append("%s:%d: '%s' (layer %d) includes '%s/' (layer %d): a folder "
                                       "includes only folders below it"
                                       % (os.path.relpath(path, root), number, here, LAYER[here],
                                          there, LAYER[there]))
    return out


def refuses(root, victim, include, folder):
    """a copy of the tree with victim including `include` (upward) must fail, naming both"""
    with tempfile.TemporaryDirectory() as tmp:
        for top in ("controller", "app"):
            shutil.copytree(os.path.join(root, top), os.path.join(tmp, top))
        with open(os.path.join(tmp, victim), "a") as f:
            f.write('#include "%s"\n' % include)
        r = subprocess.run([sys.executable, os.path.abspath(__file__), tmp],
                           stdout=subprocess.PIPE, text=True)
        print(r.stdout, end="")
        if r.returncode == 1 and victim + ":" in r.stdout and "'%s/'" % folder in r.stdout:
            print("self-test: %s including %s was refused" % (victim, include))
            return True
        print("self-test: %s including %s was NOT refused (exit %d)" % (victim, include,
                                                                       r.returncode))
        return False


def self_test(root):
    # scenario/ including run/, and surface/ including scenario/ (the geometry
    # has its own parameters and sits below the schema)
    ok = refuses(root, "app/scenario/checks.cpp", "run/runner.hpp", "run")
    ok = refuses(root, "app/surface/skin.cpp", "scenario/scenario.hpp", "scenario") and ok
    return 0 if ok else 1


def main():
    args = sys.argv[1:]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if args and args[0] == "--self-test":
        return self_test(root)
    if args:
        root = args[0]
    broken = broken_includes(root)
    for line in broken:
        print(line)
    if broken:
        return 1
    print("include layers: every include points down (%s)"
          % " < ".join("/".join(layer) for layer in LAYERS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
