#!/usr/bin/env python3
"""Redundancy of the stored policies over a sweep (docs/studies/central-redundancy: central's, like for like).

    redundancy-table.py SWEEP_DIR [OUT_DIR]

For every complete run under SWEEP_DIR/runs: its exploration alpha and epsilon (config.toml),
the distinct policies, the largest multiplicity, and the stored policies (multiplicities
counted) in the top bin of a 50-bin histogram of their speeds between the slowest and the
fastest, which is how the paper's Fig. 5b shows central's 116 of 500. Writes OUT_DIR/runs.csv
and OUT_DIR/cells.csv (median and range over seeds per setting; OUT_DIR defaults to SWEEP_DIR)
and prints the cells as a Markdown table.
"""
import csv
import json
import pathlib
import statistics
import sys
import tomllib

from study_csv import write_rows

BINS = 50


def top_bin(velocities, counts):
    """Stored policies in the fastest of BINS equal bins between the slowest and the fastest."""
    lo, hi = min(velocities), max(velocities)
    if hi == lo:
        return sum(counts)
    edge = lo + (hi - lo) * (BINS - 1) / BINS
    return sum(c for v, c in zip(velocities, counts) if v >= edge)


def read_run(folder):
    summary = json.loads((folder / "summary.json").read_text())
    training = tomllib.loads((folder / "config.toml").read_text())["training"]
    with open(folder / "policies.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    velocities = [float(r["velocity"]) for r in rows]
    counts = [int(r["multiplicity"]) for r in rows]
    return {"run": folder.name, "arch": summary["arch"], "suckers": summary["suckers"],
            "exploration_alpha": training["exploration_alpha"], "exploration_epsilon": training["exploration_epsilon"],
            "seed": summary["seed"], "stored": sum(counts), "unique_policies": len(rows),
            "largest_multiplicity": max(counts), "top_bin": top_bin(velocities, counts),
            "best_velocity": summary["best_velocity"], "best_half_mean": summary["best_half_mean"]}


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    sweep = pathlib.Path(sys.argv[1])
    out = pathlib.Path(sys.argv[2]) if len(sys.argv) == 3 else sweep
    runs = [read_run(d) for d in sorted((sweep / "runs").iterdir()) if (d / "summary.json").is_file()]
    if not runs:
        sys.exit(f"{sweep}/runs: no complete run yet")
    out.mkdir(parents=True, exist_ok=True)
    write_rows(out / "runs.csv", runs)
    cells = {}
    for r in runs:
        cells.setdefault((r["exploration_alpha"], r["exploration_epsilon"]), []).append(r)
    fields = ["unique_policies", "largest_multiplicity", "top_bin", "best_half_mean"]
    table = []
    for (alpha, eps), rs in sorted(cells.items(), reverse=True):
        row = {"exploration_alpha": alpha, "exploration_epsilon": eps, "seeds": len(rs)}
        for k in fields:
            v = [r[k] for r in rs]
            row[k + "_median"], row[k + "_min"], row[k + "_max"] = statistics.median(v), min(v), max(v)
        table.append(row)
    write_rows(out / "cells.csv", table)
    print("| exploration alpha | epsilon | seeds | distinct policies | largest multiplicity | in the top bin of 50 | best-250 mean |")
    print("|---|---|---|---|---|---|---|")
    for row in table:
        cell = [f"{row[k + '_median']:g} ({row[k + '_min']:g}-{row[k + '_max']:g})" if k != "best_half_mean" else
                f"{row[k + '_median']:.5f} ({row[k + '_min']:.5f}-{row[k + '_max']:.5f})" for k in fields]
        print(f"| {row['exploration_alpha']:g} | {row['exploration_epsilon']:g} | {row['seeds']} | " + " | ".join(cell) + " |")


if __name__ == "__main__":
    main()
