"""The study scripts of docs/studies/mechanism and docs/studies/exploration on tiny sweeps: they
read what the runs record, draw their figures, pair the exploration settings of a seed, and
refuse a sweep whose settings did not share their training."""
import csv
import json
import os
import subprocess
import sys

from conftest import EXE, ROOT

STUDIES = os.path.join(ROOT, "scripts", "studies")
# The protocol of the CLI tests' tiny training: each run takes a fraction of a second.
TINY = """
[training]
steps_per_episode = 200
schedule_episodes = 20
plateau_start = 20
max_episodes = 30
max_attempts = 1
exploration_episodes = 12
exploration_steps = 200
eval_steps = 2000
best_count = 6
"""
MECHANISM = """
[sweep]
runs = [
  {arch = "distributed", suckers = 10}, {arch = "distributed", suckers = 12}, {arch = "distributed", suckers = 15},
  {arch = "hive", suckers = 10}, {arch = "hive", suckers = 12}, {arch = "hive", suckers = 15},
  {arch = "cc", suckers = 10, centers = 2}, {arch = "cc", suckers = 12, centers = 2},
  {arch = "cc", suckers = 15, centers = 3}, {arch = "cc-hive", suckers = 12, centers = 2},
]
seeds = 2
""" + TINY
EXPLORATION = """
[sweep]
arch = "distributed"
suckers = [12, 15]
exploration_alpha = [0.005, 0.001]
exploration_epsilon = [0.006, 0.001]
seeds = 2
"""


def sweep(tmp_path, name, text):
    grid = tmp_path / f"{name}.toml"
    grid.write_text(text)
    out = tmp_path / name
    subprocess.run([EXE, "sweep", str(grid), "--out", str(out), "--jobs", "2"], check=True, capture_output=True)
    return out


def study(script, *args):
    return subprocess.run([sys.executable, os.path.join(STUDIES, script), *map(str, args)], capture_output=True, text=True)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_mechanism_figures_and_the_exploration_table(tmp_path):
    mechanism = sweep(tmp_path, "mechanism", MECHANISM)
    out = tmp_path / "mechanism-out"
    r = study("mechanism-figures.py", mechanism, out, EXE)
    assert r.returncode == 0, r.stderr
    runs = rows(out / "runs.csv")
    assert len(runs) == 20
    for name in ("mechanism.png", "ranked.png", "exploration.png", "cost.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    # Each run's row holds its own summary's end-of-training speed.
    for run in runs:
        summary = json.loads((mechanism / "runs" / run["run"] / "summary.json").read_text())
        assert float(run["training_policy_velocity"]) == summary["training_policy_velocity"]
        assert float(run["best_half_mean"]) == summary["best_half_mean"]
    cells = rows(out / "cells.csv")
    assert {(c["arch"], c["suckers"]) for c in cells} >= {("distributed", "15"), ("hive", "12"), ("cc", "15")}
    assert all(c["seeds"] == "2" for c in cells)
    assert "| 15 | distributed | 2 |" in r.stdout

    paired = sweep(tmp_path, "exploration", EXPLORATION + 'common_seeds = ["exploration_alpha", "exploration_epsilon"]\n' + TINY)
    table = tmp_path / "exploration-out"
    r = study("exploration-table.py", paired, mechanism, table)
    assert r.returncode == 0, r.stderr
    assert "4 runs identical to the mechanism sweep's" in r.stdout
    assert len(rows(table / "cells.csv")) == 8
    # Within a seed index every setting shares the training: one end-of-training speed.
    speeds = {}
    for run in rows(table / "runs.csv"):
        speeds.setdefault((run["suckers"], run["seed_index"]), set()).add(run["training_policy_velocity"])
    assert len(speeds) == 4 and all(len(v) == 1 for v in speeds.values())

    # Without common_seeds each setting trains on its own: the table refuses to pair them.
    unpaired = sweep(tmp_path, "unpaired", EXPLORATION + TINY)
    r = study("exploration-table.py", unpaired, mechanism, tmp_path / "unpaired-out")
    assert r.returncode != 0
    assert "did not share their training" in r.stderr
