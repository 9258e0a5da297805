#!/usr/bin/python3
"""The longest functions and files of the C++ sources, for keeping them short.

    scripts/code_stats.py [ROOT] [--top N] [--folders app controller]

A function is a brace-delimited body that opens at the end of a line holding
a parameter list's ')' outside any other function, found by a small brace
scanner that skips comments and string literals; its length counts its
lines from the signature's first line to the closing brace. Tables (a
function that is mostly one initializer list, such as the scenario schema)
are marked as such: their length is data, not logic. Needs only python3.
"""
import argparse
import os
import re
import sys

SIGNATURE_END = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(->\s*[\w:<>&\* ]+)?\s*\{\s*$")


def strip_code(text):
    """text with comments and string/char literals blanked, lines kept"""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join("\n" if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + (c if j < n else ""))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    with open(path) as f:
        raw = f.read()
    lines = strip_code(raw).split("\n")
    raw_lines = raw.split("\n")
    found, depth, start, start_depth = [], 0, None, 0
    for number, line in enumerate(lines, 1):
        if start is None and SIGNATURE_END.search(line) and not re.match(
                r"^\s*(if|for|while|switch|else|do|catch|namespace|class|struct)\b", line):
            # the signature may begin on an earlier line
            first = number
            while first > 1 and lines[first - 2].strip() and not lines[first - 2].rstrip().endswith(
                    (";", "}", "{", ":")) and not lines[first - 2].lstrip().startswith("#"):
                first -= 1
            start, start_depth = first, depth
        depth += line.count("{") - line.count("}")
        if start is not None and depth <= start_depth:
            body = raw_lines[start - 1:number]
            name = re.search(r"([\w:~]+)\s*\(", " ".join(l.strip() for l in body[:3]))
            table = sum(l.count(",") for l in body) > 2 * len(body) or sum(
                1 for l in body if l.strip().startswith(("{", "}", "k.", "real(", "integer(",
                                                          "choice(", "reals(", "flag(", "text(",
                                                          "file_name(", "number_list(",
                                                          "seed_key("))) > len(body) / 2
            found.append((number - start + 1, name.group(1) if name else "?", path, start, table))
            start = None
    return found


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("root", nargs="?", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    p.add_argument("--top", type=int, default=8)
    p.add_argument("--folders", nargs="*", default=["app", "controller"])
    a = p.parse_args()
    files, funcs = [], []
    for folder in a.folders:
        for d, _, names in os.walk(os.path.join(a.root, folder)):
            for name in names:
                if name.endswith((".cpp", ".hpp")):
                    path = os.path.join(d, name)
                    with open(path) as f:
                        files.append((sum(1 for _ in f), os.path.relpath(path, a.root)))
                    funcs += [(n, fn, os.path.relpath(fp, a.root), line, table)
                              for n, fn, fp, line, table in functions(path)]
    print("longest functions (tables aside):")
    for n, fn, fp, line, table in sorted([f for f in funcs if not f[4]], reverse=True)[:a.top]:
        print("  %4d  %s  %s:%d" % (n, fn, fp, line))
    tables = sorted([f for f in funcs if f[4]], reverse=True)[:3]
    if tables:
        print("tables:")
        for n, fn, fp, line, _ in tables:
            print("  %4d  %s  %s:%d" % (n, fn, fp, line))
    print("longest files:")
    for n, fp in sorted(files, reverse=True)[:a.top]:
        print("  %4d  %s" % (n, fp))
    return 0


if __name__ == "__main__":
    sys.exit(main())
