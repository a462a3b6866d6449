#!/usr/bin/env python3
"""What training learned against what exploration stored, and what training costs
(docs/studies/mechanism: the sweep of its grid.toml).

    mechanism-figures.py SWEEP_DIR OUT_DIR [CRAWLERLAB]

For every complete run under SWEEP_DIR/runs: the speed of the greedy policy training ended with
(training_policy_velocity), the best-250 mean and best policy of the exploration's stored
policies, whether the exploration collapsed (a greedy policy below half of training's within
10 episodes), the share of exploration episodes below half, and the training steps. Writes
OUT_DIR/runs.csv, OUT_DIR/cells.csv (per architecture and Ns: medians, quartiles and counts
over seeds) and three figures: mechanism.png (best-250 mean against end-of-training speed per
seed, Ns = 10, 12, 15), ranked.png (each seed's exploration policies, fastest first, against
training's speed), exploration.png (the greedy policy's speed through the exploration,
relative to training's) and cost.png (end-of-training speed against training steps at Ns = 12).
CRAWLERLAB (default build/ui/crawlerlab) measures the pulse policy for reference lines. Prints
the tables as Markdown.
"""
import pathlib
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from study_csv import write_rows  # noqa: E402
from study_runs import COLLAPSE_WITHIN, exploration_velocities, pulse_velocity, quartiles, read_runs  # noqa: E402

plt.rcParams.update({"font.size": 15, "axes.titlesize": 16, "axes.labelsize": 15, "legend.fontsize": 13,
                     "lines.linewidth": 2, "savefig.dpi": 100})
# Colours that stay apart on a projector and for the common colour-vision deficiencies (Okabe-Ito).
COLOURS = {"distributed": "#D55E00", "hive": "#0072B2", "cc": "#009E73", "cc-hive": "#CC79A7", "central": "#000000"}
MARKERS = {"distributed": "o", "hive": "s", "cc": "^", "cc-hive": "D", "central": "*"}
CENTRE_MARKERS = {("cc", 3): "v", ("cc", 4): "<", ("cc-hive", 3): "d", ("cc-hive", 4): "p"}
PNG_METADATA = {"Software": None}  # the same bytes whatever matplotlib version drew them


def label(arch, centers):
    return f"{arch} K={centers}" if arch in ("cc", "cc-hive") else arch


def compared(r):
    """The runs the mechanism compares: distributed, hive, and cc with K = 2 (K = 3 at Ns = 15)."""
    return r["arch"] in ("distributed", "hive") or (r["arch"] == "cc" and r["centers"] == (3 if r["suckers"] == 15 else 2))


def cell_rows(runs):
    cells = {}
    for r in runs:
        cells.setdefault((r["arch"], r["suckers"], r["centers"]), []).append(r)
    rows = []
    for (arch, ns, k), rs in sorted(cells.items(), key=lambda c: (c[0][1], c[0][0], c[0][2])):
        row = {"arch": arch, "suckers": ns, "centers": k, "seeds": len(rs)}
        for f in ("training_policy_velocity", "best_half_mean", "best_velocity", "training_steps", "share_below_half"):
            row[f + "_median"], row[f + "_q1"], row[f + "_q3"] = quartiles([r[f] for r in rs])
        row["best_half_below_training"] = sum(r["best_half_mean"] < r["training_policy_velocity"] for r in rs)
        row["collapsed"] = sum(r["collapsed"] for r in rs)
        row["mostly_below_half"] = sum(r["share_below_half"] > 0.5 for r in rs)
        row["retried"] = sum(r["attempts"] > 1 for r in rs)
        row["converged"] = sum(bool(r["converged"]) for r in rs)
        rows.append(row)
    return rows


def iqr(row, field, fmt="{:.4f}"):
    return f"{fmt.format(row[field + '_median'])} [{fmt.format(row[field + '_q1'])}, {fmt.format(row[field + '_q3'])}]"


def mechanism_figure(runs, pulses, path):
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.6), constrained_layout=True)
    lo, hi = 0.0, 0.0235
    for ax, ns in zip(axes, (10, 12, 15)):
        ax.plot([lo, hi], [lo, hi], color="0.6", lw=1.5, zorder=1)
        ax.axhline(pulses[ns], color="0.3", ls="--", lw=1.5, zorder=1)
        ax.text(lo + 0.0008, pulses[ns] + 0.0004, "pulse", color="0.3", fontsize=13)
        for arch in ("hive", "cc", "distributed"):
            rs = [r for r in runs if r["suckers"] == ns and r["arch"] == arch and compared(r)]
            if not rs:
                continue
            ax.scatter([r["training_policy_velocity"] for r in rs], [r["best_half_mean"] for r in rs], s=80,
                       marker=MARKERS[arch], color=COLOURS[arch], edgecolor="white", linewidth=0.8, zorder=3,
                       label=f"{label(arch, rs[0]['centers'])} ({len(rs)})")
        ax.set_xlim(lo, hi)
        ax.set_ylim(lo, hi)
        ax.set_aspect("equal")
        ax.set_title(f"Ns = {ns}")
        ax.set_xlabel("end of training: greedy speed")
        ax.legend(loc="lower right", frameon=False)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("after exploration: best-250 mean")
    fig.suptitle("What training learned (x) and what the exploration phase stored (y); the diagonal: kept")
    fig.savefig(path, metadata=PNG_METADATA)
    plt.close(fig)


def ranked_figure(sweep, runs, path):
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.4), sharey=True, constrained_layout=True)
    for ax, ns in zip(axes, (10, 12, 15)):
        for arch in ("hive", "cc", "distributed"):
            rs = [r for r in runs if r["suckers"] == ns and r["arch"] == arch and compared(r)]
            for i, r in enumerate(rs):
                v = sorted((x / r["training_policy_velocity"] for x in exploration_velocities(pathlib.Path(sweep) / "runs" / r["run"])),
                           reverse=True)
                ax.plot([(k + 0.5) / len(v) for k in range(len(v))], v, color=COLOURS[arch], alpha=0.55, lw=1.6,
                        label=f"{label(arch, r['centers'])} ({len(rs)})" if i == 0 else None)
        ax.axvline(0.5, color="0.3", ls="--", lw=1.5)
        ax.axhline(0.5, color="0.5", ls=":", lw=1.2)
        ax.text(0.49, 1.52, "best 250 ", ha="right", va="top", color="0.3", fontsize=13)
        ax.set_xlim(0, 1)
        ax.set_title(f"Ns = {ns}")
        ax.set_xlabel("stored policies, fastest first (share)")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower left", frameon=False)
    axes[0].set_ylabel("speed / end of training")
    axes[0].set_ylim(0, 1.6)
    fig.suptitle("The exploration's 500 greedy policies per seed: where the best 250 end, and what falls below half")
    fig.savefig(path, metadata=PNG_METADATA)
    plt.close(fig)


def exploration_figure(sweep, runs, path):
    panels = [("distributed", 12), ("distributed", 15), ("hive", 15)]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2), sharey=True, constrained_layout=True)
    for ax, (arch, ns) in zip(axes, panels):
        rs = [r for r in runs if r["arch"] == arch and r["suckers"] == ns]
        curves = [[v / r["training_policy_velocity"] for v in exploration_velocities(pathlib.Path(sweep) / "runs" / r["run"])]
                  for r in rs]
        for c in curves:
            ax.plot(range(1, len(c) + 1), c, color=COLOURS[arch], alpha=0.3, lw=1)
        if curves:
            n = min(len(c) for c in curves)
            ax.plot(range(1, n + 1), [statistics.median(c[e] for c in curves) for e in range(n)], color="black", lw=2.5,
                    label="median over seeds")
        ax.axhline(1.0, color="0.5", lw=1.2)
        ax.axhline(0.5, color="0.5", ls=":", lw=1.2)
        ax.set_xscale("log")
        ax.set_title(f"{arch}, Ns = {ns} ({len(rs)} seeds)")
        ax.set_xlabel("exploration episode")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("greedy speed / end of training")
    axes[0].set_ylim(0, 1.6)
    axes[0].legend(loc="upper right", frameon=False)
    fig.suptitle("The greedy policy through the exploration phase (alpha, epsilon: the paper's)")
    fig.savefig(path, metadata=PNG_METADATA)
    plt.close(fig)


def cost_figure(runs, pulse, path):
    fig, ax = plt.subplots(figsize=(12, 6.6), constrained_layout=True)
    runs_at_12 = [r for r in runs if r["suckers"] == 12]
    points = sorted({(r["arch"], r["centers"]) for r in runs if r["suckers"] == 12},
                    key=lambda p: statistics.median(r["training_steps"] for r in runs if (r["arch"], r["centers"]) == p and r["suckers"] == 12))
    for arch, k in points:
        rs = [r for r in runs if r["suckers"] == 12 and (r["arch"], r["centers"]) == (arch, k)]
        x = [r["training_steps"] for r in rs]
        y = [r["training_policy_velocity"] for r in rs]
        marker = CENTRE_MARKERS.get((arch, k), MARKERS[arch])
        ax.scatter(x, y, s=28, marker=marker, color=COLOURS[arch], alpha=0.45, linewidth=0)
        (mx, x1, x3), (my, y1, y3) = quartiles(x), quartiles(y)
        ax.errorbar([mx], [my], xerr=[[mx - x1], [x3 - mx]], yerr=[[my - y1], [y3 - my]], marker=marker,
                    markersize=13, color=COLOURS[arch], markeredgecolor="white", capsize=4, lw=2)
        # Each median named beside itself: nine points in four colours need no legend hunt.
        ax.annotate(label(arch, k), (mx, my), xytext=(9, -22 if arch == "central" else 7), textcoords="offset points", color=COLOURS[arch],
                    fontsize=14, fontweight="bold")
    ax.axhline(pulse, color="0.3", ls="--", lw=1.5)
    ax.text(0.01, pulse + 0.0001, "pulse", color="0.3", transform=ax.get_yaxis_transform(), va="bottom")
    ax.set_xscale("log")
    steps = [r["training_steps"] for r in runs_at_12]
    ax.set_xlim(min(steps) / 1.3, max(steps) * 1.8)  # room for the rightmost name
    ax.set_xlabel("environment steps of training (all attempts)")
    ax.set_ylabel("end of training: greedy speed")
    ax.set_title(f"Ns = 12: speed reached against training cost ({len(runs_at_12)} runs; medians and quartiles, dots: seeds)")
    ax.grid(alpha=0.3, which="both")
    fig.savefig(path, metadata=PNG_METADATA)
    plt.close(fig)


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    sweep, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    crawlerlab = pathlib.Path(sys.argv[3]) if len(sys.argv) == 4 else pathlib.Path("build/ui/crawlerlab")
    runs = read_runs(sweep)
    out.mkdir(parents=True, exist_ok=True)
    write_rows(out / "runs.csv", runs)
    cells = cell_rows(runs)
    write_rows(out / "cells.csv", cells)
    pulses = {ns: pulse_velocity(crawlerlab, ns) for ns in (10, 12, 15)}
    mechanism_figure(runs, pulses, out / "mechanism.png")
    ranked_figure(sweep, runs, out / "ranked.png")
    exploration_figure(sweep, runs, out / "exploration.png")
    cost_figure(runs, pulses[12], out / "cost.png")

    print(f"| Ns | architecture | seeds | end of training | best-250 mean | best-250 below end of training | "
          f"collapse within {COLLAPSE_WITHIN} episodes | exploration below half | seeds with most below half |")
    print("|---|---|---|---|---|---|---|---|---|")
    for c in cells:
        if compared(c):
            print(f"| {c['suckers']} | {label(c['arch'], c['centers'])} | {c['seeds']} | {iqr(c, 'training_policy_velocity')} | "
                  f"{iqr(c, 'best_half_mean')} | {c['best_half_below_training']} of {c['seeds']} | "
                  f"{c['collapsed']} of {c['seeds']} | {iqr(c, 'share_below_half', '{:.2f}')} | {c['mostly_below_half']} of {c['seeds']} |")
    print()
    print("| architecture (Ns = 12) | seeds | training steps | end of training | best-250 mean | retried |")
    print("|---|---|---|---|---|---|")
    for c in sorted((c for c in cells if c["suckers"] == 12), key=lambda c: c["training_steps_median"]):
        steps = f"{c['training_steps_median'] / 1e6:.0f} M [{c['training_steps_q1'] / 1e6:.0f}, {c['training_steps_q3'] / 1e6:.0f}]"
        print(f"| {label(c['arch'], c['centers'])} | {c['seeds']} | {steps} | {iqr(c, 'training_policy_velocity')} | "
              f"{iqr(c, 'best_half_mean')} | {c['retried']} of {c['seeds']} |")
    print()
    print("pulse: " + ", ".join(f"Ns = {ns}: {v:.5f}" for ns, v in pulses.items()))


if __name__ == "__main__":
    main()
