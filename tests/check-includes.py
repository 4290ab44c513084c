#!/usr/bin/env python3
"""The include graph of src/: layers and cycles.

Each folder of src/ is a layer (its meson.build declares the library, and
its include path is the folder alone, the layers below coming through
their dependencies), so an upward #include does not compile; this checks
the same from the sources and says where, and finds what the build
cannot: a cycle between modules (x.c includes y.h and y.c includes x.h,
or longer), which makes two files need each other.  A module is a .c
file and its header of the same name.  It also holds the size limits: a
source file of at most 800 lines, a function of at most 80 (from the line
of its name to its closing brace, as clang-format lays C out).

usage: check-includes.py SRCDIR
"""
import os
import re
import sys

LAYERS = ["base", "casedata", "input", "solve", "export", "pipeline", "render", "cli"]
MAX_LINES = 800
MAX_FUNCTION = 80
# a function definition at the left margin: its name line, then "{" alone
DEFINITION = re.compile(r"^[a-z_].*[\w*]\s*\**\w+\(")
INCLUDE = re.compile(r'^#include "([a-z_0-9]+)\.h"', re.M)


def main():
    src = sys.argv[1]
    layer_of, files = {}, {}
    for i, layer in enumerate(LAYERS):
        folder = os.path.join(src, layer)
        for f in sorted(os.listdir(folder)):
            if f.endswith((".c", ".h")):
                mod = f[:-2]
                if mod in layer_of and layer_of[mod] != i:
                    print("FAIL %s: module in two layers" % mod)
                layer_of[mod] = i
                files.setdefault(mod, []).append(os.path.join(folder, f))
    for f in os.listdir(src):
        if f.endswith((".c", ".h")):
            print("FAIL src/%s: outside every layer's folder" % f)
    bad = 0
    deps = {m: set() for m in files}
    for mod, paths in files.items():
        for p in paths:
            with open(p, encoding="utf-8") as fh:
                text = fh.read()
            lines = text.count("\n")
            if lines > MAX_LINES:
                print("FAIL %s: %d lines (at most %d: split it by job)" % (p, lines, MAX_LINES))
                bad += 1
            for inc in INCLUDE.findall(text):
                if inc in ("config", "format_pow5") or inc == mod:
                    continue
                if inc not in layer_of:
                    print("FAIL %s: includes %s.h, which no layer has" % (p, inc))
                    bad += 1
                elif layer_of[inc] > layer_of[mod]:
                    print("FAIL %s (%s): includes %s.h of %s, a layer above" %
                          (p, LAYERS[layer_of[mod]], inc, LAYERS[layer_of[inc]]))
                    bad += 1
                elif p.endswith(".c"):
                    deps[mod].add(inc)
    # a header's includes are its includer's too: modefig.c needs figures
    # when modefig.h includes figures.h
    hdr = {}
    for mod, paths in files.items():
        for p in paths:
            if p.endswith(".h"):
                with open(p, encoding="utf-8") as fh:
                    hdr[mod] = {i for i in INCLUDE.findall(fh.read()) if i in files and i != mod}
    # a header alone (results.h, run.h) is data, not a module with code: the
    # edges go through it to the modules with a .c that it includes
    code = {m for m, paths in files.items() if any(p.endswith(".c") for p in paths)}
    for mod in deps:
        reach, todo = set(), list(deps[mod] | hdr.get(mod, set()))
        while todo:
            n = todo.pop()
            if n == mod or n in reach:
                continue
            reach.add(n)
            todo.extend(hdr.get(n, ()))
        deps[mod] = {n for n in reach if n in code}
    # cycles between modules (a .c including another module's header is an
    # edge): each strongly connected group of more than one module
    index, low, on, stack, groups = {}, {}, set(), [], []

    def strong(m):
        index[m] = low[m] = len(index)
        stack.append(m)
        on.add(m)
        for n in sorted(deps[m]):
            if n not in deps:
                continue
            if n not in index:
                strong(n)
                low[m] = min(low[m], low[n])
            elif n in on:
                low[m] = min(low[m], index[n])
        if low[m] == index[m]:
            g = []
            while True:
                n = stack.pop()
                on.discard(n)
                g.append(n)
                if n == m:
                    break
            if len(g) > 1:
                groups.append(sorted(g))

    for mod in sorted(files):
        for path in files[mod]:
            if not path.endswith(".c"):
                continue
            lines = open(path, encoding="utf-8").read().split("\n")
            start, body = None, False
            for i, line in enumerate(lines):
                if not body and DEFINITION.match(line):
                    start = i
                if not body and start is not None and line.rstrip().endswith(";"):
                    start = None  # a declaration, however many lines it takes
                elif line == "{" and not body:
                    start = i - 1 if start is None else start
                    body = True
                elif line == "}" and body:
                    body = False
                    if i - start > MAX_FUNCTION:
                        print("FAIL %s:%d: a function of %d lines (at most %d): %s"
                              % (path, start + 1, i - start, MAX_FUNCTION, lines[start].strip()[:60]))
                        bad += 1
                    start = None
    sys.setrecursionlimit(10000)
    for m in sorted(deps):
        if m not in index:
            strong(m)
    for g in groups:
        print("FAIL include cycle among %s" % ", ".join(g))
        bad += 1
    print("includes: %d passed, %d failed" % (0 if bad else 1, bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
