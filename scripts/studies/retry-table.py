#!/usr/bin/env python3
"""The distributed retry variant over a sweep (docs/studies/distributed-retry).

    retry-table.py OUT_DIR SWEEP_DIR...

For every complete run under each SWEEP_DIR/runs: Ns, retry_keeps_tables (config.toml), the seed,
the attempts, whether it converged, the best-250 mean and the best velocity. Seeds are paired:
the study's two grids vary the same fields, so a point gets the same seeds in both, its first
attempt is the same run and only what a retry does differs. Writes OUT_DIR/runs.csv and
OUT_DIR/cells.csv (per Ns and setting: median, range, how many seeds retried) and prints the
cells and the paired differences as Markdown tables.
"""
import json
import pathlib
import statistics
import sys
import tomllib

from study_csv import write_rows


def read_run(folder):
    summary = json.loads((folder / "summary.json").read_text())
    training = tomllib.loads((folder / "config.toml").read_text())["training"]
    return {"run": folder.name, "suckers": summary["suckers"], "retry_keeps_tables": training.get("retry_keeps_tables", False),
            "seed": summary["seed"], "attempts": summary["attempts"], "converged": summary["converged"],
            "best_half_mean": summary["best_half_mean"], "best_velocity": summary["best_velocity"],
            "unique_policies": summary["unique_policies"]}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    runs = [read_run(d) for sweep in map(pathlib.Path, sys.argv[2:]) for d in sorted((sweep / "runs").iterdir())
            if (d / "summary.json").is_file()]
    if not runs:
        sys.exit("no complete run yet")
    out.mkdir(parents=True, exist_ok=True)
    runs.sort(key=lambda r: (r["suckers"], r["retry_keeps_tables"], r["seed"]))
    write_rows(out / "runs.csv", runs)
    cells = {}
    for r in runs:
        cells.setdefault((r["suckers"], r["retry_keeps_tables"]), []).append(r)
    rows = []
    for (ns, keeps), rs in sorted(cells.items()):
        means = [r["best_half_mean"] for r in rs]
        rows.append({"suckers": ns, "retry_keeps_tables": keeps, "seeds": len(rs),
                     "retried": sum(r["attempts"] > 1 for r in rs), "converged": sum(r["converged"] for r in rs),
                     "best_half_mean_median": statistics.median(means), "best_half_mean_min": min(means),
                     "best_half_mean_max": max(means),
                     "best_velocity_median": statistics.median(r["best_velocity"] for r in rs)})
    write_rows(out / "cells.csv", rows)
    print("| Ns | retry keeps tables | seeds | retried | converged | best-250 mean: median [min, max] | best velocity, median |")
    print("|---|---|---|---|---|---|---|")
    for c in rows:
        print(f"| {c['suckers']} | {'yes' if c['retry_keeps_tables'] else 'no (paper)'} | {c['seeds']} | {c['retried']} | "
              f"{c['converged']} | {c['best_half_mean_median']:.5f} [{c['best_half_mean_min']:.5f}, "
              f"{c['best_half_mean_max']:.5f}] | {c['best_velocity_median']:.5f} |")
    # Paired by seed: keeps minus draws new, for the seeds that retried (the others are one run).
    print("\n| Ns | seeds that retried | keeps - new, best-250 mean, each seed | keeps above in |")
    print("|---|---|---|---|")
    for ns in sorted({r["suckers"] for r in runs}):
        new = {r["seed"]: r for r in cells.get((ns, False), [])}
        keep = {r["seed"]: r for r in cells.get((ns, True), [])}
        diffs = [keep[s]["best_half_mean"] - new[s]["best_half_mean"] for s in sorted(new) if s in keep and new[s]["attempts"] > 1]
        above = sum(d > 0 for d in diffs)
        print(f"| {ns} | {len(diffs)} | {', '.join(f'{d:+.5f}' for d in diffs) or '-'} | {above} of {len(diffs)} |")


if __name__ == "__main__":
    main()
