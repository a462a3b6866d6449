#!/usr/bin/env python3
"""Compares two `crawlerlab reproduce` (or train) output trees as the refactors require:
every CSV, NPY, JSON and PNG byte for byte, except what measures wall time: timings.csv files,
and JSON keys about seconds, speed of the machine, memory or the output path. Markdown
reports carry wall times and are skipped. Prints each difference; exits 1 if there is any.

    python3 scripts/compare-outputs.py OLD_DIR NEW_DIR
"""
import json
import os
import sys

VOLATILE_KEYS = ("seconds", "steps_per_second", "wall", "peak_", "rss", "out")


def scrub(v):
    if isinstance(v, dict):
        return {k: scrub(x) for k, x in v.items() if not any(s in k for s in VOLATILE_KEYS)}
    if isinstance(v, list):
        return [scrub(x) for x in v]
    return v


def files(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            rel = os.path.relpath(os.path.join(d, n), root)
            if n.endswith((".csv", ".npy", ".json", ".png")) and n != "timings.csv":
                out.add(rel)
    return out


def main(a, b):
    fa, fb = files(a), files(b)
    bad = 0
    for rel in sorted(fa ^ fb):
        print(("only in %s: " % (a if rel in fa else b)) + rel)
        bad += 1
    same = 0
    for rel in sorted(fa & fb):
        pa, pb = os.path.join(a, rel), os.path.join(b, rel)
        if rel.endswith(".json"):
            eq = scrub(json.load(open(pa))) == scrub(json.load(open(pb)))
        else:
            eq = open(pa, "rb").read() == open(pb, "rb").read()
        if eq:
            same += 1
        else:
            print("differs: " + rel)
            bad += 1
    print("%d files identical, %d differences" % (same, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
