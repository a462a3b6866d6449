#!/usr/bin/env python3
"""Tables of a seed study: one row per run and one per cell (median and range over seeds).

    init-study-table.py RUNS_DIR OUT_DIR

Reads every RUNS_DIR/*/summary.json with its config.toml and writes OUT_DIR/runs.csv and
OUT_DIR/cells.csv; prints the cells as a Markdown table on stdout.
"""
import csv
import json
import pathlib
import statistics
import sys
import tomllib

RUN_FIELDS = ["arch", "centers", "suckers", "init", "seed", "converged", "converged_episode", "attempts",
              "best_half_mean", "best_velocity", "unique_policies", "learning_steps", "wall_seconds"]


def read_runs(runs_dir):
    rows = []
    for summary in sorted(pathlib.Path(runs_dir).glob("*/summary.json")):
        s = json.loads(summary.read_text())
        cfg = tomllib.loads((summary.parent / "config.toml").read_text())["training"]
        row = {k: s.get(k) for k in RUN_FIELDS}
        row["init"] = cfg["init"]
        row["centers"] = cfg.get("centers", 0)
        rows.append(row)
    rows.sort(key=lambda r: (r["arch"], r["centers"], r["suckers"], r["init"], r["seed"]))
    return rows


def spread(values, fmt):
    return fmt.format(statistics.median(values)), fmt.format(min(values)), fmt.format(max(values))


def main():
    runs_dir, out_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    rows = read_runs(runs_dir)
    with open(out_dir / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=RUN_FIELDS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r[k] is None else r[k]) for k in RUN_FIELDS})
    cells = {}
    for r in rows:
        cells.setdefault((r["arch"], r["centers"], r["suckers"], r["init"]), []).append(r)
    header = ["arch", "centers", "suckers", "init", "seeds", "converged",
              "best250_median", "best250_min", "best250_max", "best_median", "best_min", "best_max",
              "unique_median", "unique_min", "unique_max", "wall_seconds_median"]
    table = []
    for (arch, k, ns, init), rs in sorted(cells.items()):
        b250 = spread([r["best_half_mean"] for r in rs], "{:.5f}")
        best = spread([r["best_velocity"] for r in rs], "{:.5f}")
        uniq = spread([r["unique_policies"] for r in rs], "{:g}")
        wall = "{:.0f}".format(statistics.median(r["wall_seconds"] for r in rs))
        seeds = " ".join(str(r["seed"]) for r in rs)
        conv = "{} of {}".format(sum(bool(r["converged"]) for r in rs), len(rs))
        table.append([arch, k, ns, init, seeds, conv, *b250, *best, *uniq, wall])
    with open(out_dir / "cells.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(table)
    print("| architecture | Ns | init | seeds | converged | best-250 mean: median (range) | best: median (range) | distinct policies: median (range) |")
    print("|---|---|---|---|---|---|---|---|")
    for t in table:
        arch = t[0] if t[1] == 0 else "{} K={}".format(t[0], t[1])
        print("| {} | {} | {} | {} | {} | {} ({}-{}) | {} ({}-{}) | {} ({}-{}) |".format(
            arch, t[2], t[3], len(t[4].split()), t[5], *t[6:15]))


if __name__ == "__main__":
    main()
