#!/usr/bin/env python3
"""Pinned results: results.json and every CSV of the shipped and test cases
against tests/golden-results/, field by field (the CSVs every 16th row and
the last, so the goldens stay small).

Each case runs as a user runs it (the default template's analyses, -f
json,csv) and every number is compared with its golden twin within 1e-9 of
the field's scale: the largest magnitude of the array (or CSV column) it
belongs to, so a value near a node is judged against its neighbours, not
against itself.  Words, names, flags and shapes must be equal; a key that
appears or goes missing fails.  Fields that hold round-off (residuals,
differences between two exact paths) only have to stay round-off.  The
provenance (version, library versions) is not pinned.

    VR_REGENERATE_RESULTS=1 tests/compare-results.py VIBREPORT ROOT

rewrites the goldens: review the diff before committing it.
usage: compare-results.py VIBREPORT ROOT
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

REL = 1e-9
ROUNDOFF = {"residual", "modal_superposition_difference", "orthonormality", "caughey_residual", "symmetry",
            "mass_condition", "modal_difference", "eigen_residual"}
UNPINNED = {"blas", "generator", "provenance"}
CASES = ["cases/*.yaml", "tests/data/*.yaml", "tests/data/layout/*.yaml"]

failures = []


def fail(where, what):
    failures.append("%s: %s" % (where, what))


def scale_of(v):
    if isinstance(v, bool) or v is None:
        return 0.0
    if isinstance(v, (int, float)):
        return abs(v)
    if isinstance(v, list):
        return max((scale_of(x) for x in v), default=0.0)
    return 0.0


def compare(a, b, where, scale, key):
    if isinstance(b, bool) or b is None or isinstance(b, str):
        if a != b:
            fail(where, "%r, golden %r" % (a, b))
        return
    if isinstance(b, (int, float)):
        if isinstance(a, bool) or not isinstance(a, (int, float)):
            fail(where, "%r, golden the number %r" % (a, b))
        elif key in ROUNDOFF:
            if not (abs(a) <= 1e-9 and abs(b) <= 1e-9) and abs(a - b) > REL * max(abs(a), abs(b)):
                fail(where, "%r, golden %r (round-off grew)" % (a, b))
        elif abs(a - b) > REL * max(scale, abs(b), 1e-300):
            fail(where, "%r, golden %r (scale %g)" % (a, b, scale))
        return
    if isinstance(b, list):
        if not isinstance(a, list) or len(a) != len(b):
            fail(where, "a list of %s, golden %d" % (len(a) if isinstance(a, list) else "none", len(b)))
            return
        s = scale_of(b) if all(not isinstance(x, dict) for x in b) else 0.0
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, "%s[%d]" % (where, i), s if s else scale_of(y), key)
        return
    if isinstance(b, dict):
        if not isinstance(a, dict):
            fail(where, "not an object")
            return
        for k in sorted(set(a) | set(b)):
            if k in UNPINNED:
                continue
            if k not in a:
                fail(where, "%s is missing" % k)
            elif k not in b:
                fail(where, "%s is new (regenerate the goldens if it is meant)" % k)
            else:
                compare(a[k], b[k], "%s.%s" % (where, k), scale_of(b[k]), k)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


STRIDE = 16  # the golden CSVs keep every 16th row and the last, each with its row number


def thin_csv(src, dst):
    head, rows = read_csv(src)
    with open(dst, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["row"] + head)
        for i, r in enumerate(rows):
            if i % STRIDE == 0 or i == len(rows) - 1:
                w.writerow([i + 1] + r)


def compare_csv(a, b, where):
    ha, ra = read_csv(a)
    hb, rb = read_csv(b)
    if ["row"] + ha != hb:
        fail(where, "header %r, golden %r" % (ha, hb[1:]))
        return
    if not rb or len(ra) != int(rb[-1][0]):
        fail(where, "%d rows, golden %s" % (len(ra), rb[-1][0] if rb else 0))
        return
    for c in range(1, len(hb)):
        col = [float(r[c]) for r in rb]
        s = max((abs(x) for x in col), default=0.0)
        lag = hb[c].startswith("lag_")
        for i, r in enumerate(rb):
            x = float(ra[int(r[0]) - 1][c - 1])
            if abs(x - col[i]) > REL * max(math.pi if lag else s, 1e-300):
                fail(where, "row %s, %s: %r, golden %r (scale %g)" % (r[0], hb[c], x, col[i], s))
                break


def cases(root):
    import glob
    out = []
    for pat in CASES:  # relative to the checkout: results.json names the case as given
        out += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, pat)))
    return out


def main():
    vib, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    golden = os.path.join(root, "tests", "golden-results")
    regen = os.environ.get("VR_REGENERATE_RESULTS") == "1"
    n = 0
    with tempfile.TemporaryDirectory() as tmp:
        for path in cases(root):
            stem = os.path.splitext(os.path.basename(path))[0]
            out = os.path.join(tmp, stem)
            p = subprocess.run([vib, "-q", "-f", "json,csv", "-o", out, path], capture_output=True, text=True,
                               cwd=root, env=dict(os.environ, SOURCE_DATE_EPOCH="0"))
            if p.returncode not in (0,):
                fail(stem, "exit %d: %s" % (p.returncode, p.stderr.strip()[:300]))
                continue
            gdir = os.path.join(golden, stem)
            files = sorted(f for f in os.listdir(out) if f.endswith((".json", ".csv")))
            if regen:
                shutil.rmtree(gdir, ignore_errors=True)
                os.makedirs(gdir)
                for f in files:
                    if f.endswith(".csv"):
                        thin_csv(os.path.join(out, f), os.path.join(gdir, f))
                    else:
                        shutil.copy(os.path.join(out, f), gdir)
                print("regenerated", gdir)
                continue
            n += 1
            if not os.path.isdir(gdir):
                fail(stem, "no golden results (VR_REGENERATE_RESULTS=1 makes them)")
                continue
            want = sorted(os.listdir(gdir))
            if files != want:
                fail(stem, "files %s, golden %s" % (files, want))
            for f in files:
                if f not in want:
                    continue
                a, b = os.path.join(out, f), os.path.join(gdir, f)
                if f.endswith(".json"):
                    with open(a) as fa, open(b) as fb:
                        compare(json.load(fa), json.load(fb), "%s/%s" % (stem, f), 0.0, "")
                else:
                    compare_csv(a, b, "%s/%s" % (stem, f))
    for f in failures[:40]:
        print("FAIL", f)
    if len(failures) > 40:
        print("... and %d more" % (len(failures) - 40))
    print("golden-results: %d passed, %d failed" % (n - len({f.split('/')[0].split(':')[0] for f in failures}),
                                                   len({f.split('/')[0].split(':')[0] for f in failures})))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
