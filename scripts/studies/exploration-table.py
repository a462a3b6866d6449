#!/usr/bin/env python3
"""Which exploration keeps what training learned (docs/studies/exploration: the sweep of its
grid.toml), against the hive of the same seeds.

    exploration-table.py EXPLORATION_SWEEP MECHANISM_SWEEP OUT_DIR

EXPLORATION_SWEEP varies the exploration's alpha and epsilon for distributed with
common_seeds, so the settings of one seed index share their training: this script checks
that (the same end-of-training speed in every setting, and the paper's setting the same run
as MECHANISM_SWEEP's distributed one) and exits 1 otherwise. The hive runs
of MECHANISM_SWEEP (docs/studies/mechanism) at the same Ns and seed index are the comparison:
both sweeps seed as `reproduce` does. Writes OUT_DIR/runs.csv and OUT_DIR/cells.csv (per Ns and
setting: best-250 mean, best policy, distinct policies, largest multiplicity, collapses, seeds
above the hive) and prints the table and the settings that put distributed above the hive at
every Ns, as Markdown.
"""
import pathlib
import statistics
import sys

from study_csv import write_rows
from study_runs import COLLAPSE_WITHIN, read_runs, seed_index


def indexed(sweep):
    runs = read_runs(sweep)
    index = seed_index(sweep)
    for r in runs:
        r["seed_index"] = index[r["run"]]
    return runs


def spread(values, fmt):
    return f"{fmt.format(statistics.median(values))} ({fmt.format(min(values))}-{fmt.format(max(values))})"


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    explore, mechanism, out = (pathlib.Path(a) for a in sys.argv[1:])
    runs = indexed(explore)
    hive = {(r["suckers"], r["seed_index"]): r for r in indexed(mechanism) if r["arch"] == "hive"}

    # The pairing common_seeds promises: one training per (Ns, seed index).
    trained = {}
    for r in runs:
        trained.setdefault((r["suckers"], r["seed_index"]), set()).add(r["training_policy_velocity"])
    unpaired = [k for k, v in trained.items() if len(v) != 1]
    if unpaired:
        sys.exit(f"{explore}: the settings of (Ns, seed index) {unpaired} did not share their training")

    # The paper's setting is the mechanism sweep's own distributed run of the same seed index
    # (both seed as reproduce does): the same numbers, or the sweeps do not pair.
    mine = {(r["suckers"], r["seed_index"]): r for r in indexed(mechanism) if r["arch"] == "distributed"}
    same = [r for r in runs if (r["exploration_alpha"], r["exploration_epsilon"]) == (0.005, 0.006)]
    for r in same:
        m = mine.get((r["suckers"], r["seed_index"]))
        if m is None or (m["best_half_mean"], m["unique_policies"]) != (r["best_half_mean"], r["unique_policies"]):
            sys.exit(f"{r['run']}: differs from the mechanism sweep's distributed run of the same seed index")

    for r in runs:
        h = hive.get((r["suckers"], r["seed_index"]))
        if h is None:
            sys.exit(f"{mechanism}: no hive run at Ns = {r['suckers']}, seed index {r['seed_index']}")
        r["hive_best_half_mean"] = h["best_half_mean"]
        r["above_hive"] = r["best_half_mean"] > h["best_half_mean"]
    out.mkdir(parents=True, exist_ok=True)
    write_rows(out / "runs.csv", sorted(runs, key=lambda r: (r["suckers"], -r["exploration_alpha"], -r["exploration_epsilon"], r["seed_index"])))

    cells = {}
    for r in runs:
        cells.setdefault((r["suckers"], r["exploration_alpha"], r["exploration_epsilon"]), []).append(r)
    rows = []
    for (ns, alpha, eps), rs in sorted(cells.items(), key=lambda c: (c[0][0], -c[0][1], -c[0][2])):
        row = {"suckers": ns, "exploration_alpha": alpha, "exploration_epsilon": eps, "seeds": len(rs)}
        for f in ("training_policy_velocity", "best_half_mean", "best_velocity", "unique_policies", "largest_multiplicity",
                  "hive_best_half_mean"):
            v = [r[f] for r in rs]
            row[f + "_median"], row[f + "_min"], row[f + "_max"] = statistics.median(v), min(v), max(v)
        row["collapsed"] = sum(r["collapsed"] for r in rs)
        row["above_hive"] = sum(r["above_hive"] for r in rs)
        rows.append(row)
    write_rows(out / "cells.csv", rows)

    print(f"| Ns | exploration alpha | epsilon | seeds | best-250 mean | best policy | distinct policies | "
          f"largest multiplicity | collapse within {COLLAPSE_WITHIN} | above the hive |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for row, (key, rs) in zip(rows, sorted(cells.items(), key=lambda c: (c[0][0], -c[0][1], -c[0][2]))):
        print(f"| {row['suckers']} | {row['exploration_alpha']:g} | {row['exploration_epsilon']:g} | {row['seeds']} | "
              f"{spread([r['best_half_mean'] for r in rs], '{:.4f}')} | {spread([r['best_velocity'] for r in rs], '{:.4f}')} | "
              f"{spread([r['unique_policies'] for r in rs], '{:g}')} | {spread([r['largest_multiplicity'] for r in rs], '{:g}')} | "
              f"{row['collapsed']} of {row['seeds']} | {row['above_hive']} of {row['seeds']} |")
    print()
    for ns in sorted({r["suckers"] for r in runs}):
        h = [hive[(ns, k)]["best_half_mean"] for k in sorted({r["seed_index"] for r in runs if r["suckers"] == ns})]
        t = [next(iter(trained[(ns, k)])) for k in sorted({r["seed_index"] for r in runs if r["suckers"] == ns})]
        print(f"Ns = {ns}: hive best-250 mean {spread(h, '{:.4f}')}; distributed end of training {spread(t, '{:.4f}')}")
    settings = sorted({(r["exploration_alpha"], r["exploration_epsilon"]) for r in runs}, reverse=True)
    every_seed = [s for s in settings if all(row["above_hive"] == row["seeds"] for row in rows
                                             if (row["exploration_alpha"], row["exploration_epsilon"]) == s)]
    by_median = [s for s in settings if all(row["best_half_mean_median"] > row["hive_best_half_mean_median"] for row in rows
                                            if (row["exploration_alpha"], row["exploration_epsilon"]) == s)]
    fmt = lambda ss: ", ".join(f"({a:g}, {e:g})" for a, e in ss) or "none"
    print(f"the paper's setting: {len(same)} runs identical to the mechanism sweep's of the same seed index")
    print(f"above the hive in every seed at every Ns: {fmt(every_seed)}")
    print(f"median above the hive's at every Ns: {fmt(by_median)}")


if __name__ == "__main__":
    main()
