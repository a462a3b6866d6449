#!/usr/bin/env python3
"""Compares two `crawlerlab reproduce` (or train) output trees as the refactors require:
every CSV, NPY, JSON and PNG byte for byte, except what measures wall time: timings.csv files,
and JSON keys about seconds, speed of the machine, memory, the output path or the host and
process that trained a run (a sweep's status/ files). Markdown
reports carry wall times and are skipped. Prints each difference; exits 1 if there is any.
With --schema, JSON files are compared on the keys both sides have (a -1 and a null episode
count as equal), CSV files on the columns both have, and the keys, columns and files only the
new side has are listed without counting as differences: for a change that adds fields.

    python3 scripts/compare-outputs.py [--schema] OLD_DIR NEW_DIR
"""
import json
import os
import sys

VOLATILE_KEYS = ("seconds", "per_second", "wall", "peak_", "rss", "out", "host", "pid")


def scrub(v):
    if isinstance(v, dict):
        return {k: scrub(x) for k, x in v.items() if not any(s in k for s in VOLATILE_KEYS)}
    if isinstance(v, list):
        return [scrub(x) for x in v]
    return v


def common(a, b):
    """a and b restricted to their shared keys, and the keys only one of them has."""
    if isinstance(a, dict) and isinstance(b, dict):
        keys = a.keys() & b.keys()
        extra = sorted(a.keys() ^ b.keys())
        ra, rb = {}, {}
        for k in keys:
            x, y, e = common(a[k], b[k])
            ra[k], rb[k] = x, y
            extra += [k + "." + n for n in e]
        return ra, rb, extra
    if a in (-1, None) and b in (-1, None):
        return None, None, []
    return a, b, []


def csv_common(text_a, text_b):
    """Two CSV texts restricted to the columns both headers have, and the columns only one has."""
    rows_a = [line.split(",") for line in text_a.splitlines()]
    rows_b = [line.split(",") for line in text_b.splitlines()]
    if not rows_a or not rows_b:
        return rows_a, rows_b, []
    shared = [c for c in rows_a[0] if c in rows_b[0]]
    ia = [rows_a[0].index(c) for c in shared]
    ib = [rows_b[0].index(c) for c in shared]
    extra = sorted(set(rows_a[0]) ^ set(rows_b[0]))
    pick = lambda rows, idx: [[r[i] if i < len(r) else None for i in idx] for r in rows]
    return pick(rows_a, ia), pick(rows_b, ib), extra


def files(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            rel = os.path.relpath(os.path.join(d, n), root)
            if n.endswith((".csv", ".npy", ".json", ".png")) and n != "timings.csv":
                out.add(rel)
    return out


def main(a, b, schema=False):
    fa, fb = files(a), files(b)
    bad = 0
    for rel in sorted(fa ^ fb):
        print(("only in %s: " % (a if rel in fa else b)) + rel)
        bad += 0 if schema and rel in fb else 1
    same = 0
    schema_keys = set()
    for rel in sorted(fa & fb):
        pa, pb = os.path.join(a, rel), os.path.join(b, rel)
        if rel.endswith(".json"):
            ja, jb = scrub(json.load(open(pa))), scrub(json.load(open(pb)))
            if schema:
                ja, jb, extra = common(ja, jb)
                for k in extra:
                    schema_keys.add(k)
            eq = ja == jb
        elif schema and rel.endswith(".csv"):
            ca, cb, extra = csv_common(open(pa).read(), open(pb).read())
            for k in extra:
                schema_keys.add(os.path.basename(rel) + ":" + k)
            eq = ca == cb
        else:
            eq = open(pa, "rb").read() == open(pb, "rb").read()
        if eq:
            same += 1
        else:
            print("differs: " + rel)
            bad += 1
    if schema_keys:
        print("keys or columns only one side has (schema): " + ", ".join(sorted(schema_keys)))
    print("%d files identical, %d differences" % (same, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    args = [x for x in sys.argv[1:] if x != "--schema"]
    if len(args) != 2:
        sys.exit(__doc__)
    sys.exit(main(args[0], args[1], "--schema" in sys.argv))
