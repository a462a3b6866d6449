"""examples/neural_policy.py (PPO on the central view) runs end to end: its --smoke run trains,
scores its stored greedy policies with the engine's protocol and prints a table row."""
import math
import os
import re
import subprocess
import sys

import pytest

from conftest import BUILD, ROOT

SCRIPT = os.path.join(ROOT, "examples", "neural_policy.py")


def run_script(*args):
    """Runs the example with the build's package first on the path; returns the finished process."""
    env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True, env=env, timeout=600)


def test_smoke_run_prints_a_row_with_a_finite_velocity(tmp_path):
    """--smoke trains, prints a table row with finite speeds on stdout and writes its results."""
    pytest.importorskip("torch")
    r = run_script("--smoke", "--out", str(tmp_path))
    assert r.returncode == 0, r.stderr
    # | Ns | seed | best-k mean | best policy | ...
    rows = re.findall(r"^\| (\d+) \| (\d+) \| (\S+) \| (\S+) \|", r.stdout, re.M)
    assert rows, r.stdout
    for ns, seed, best_mean, best in rows:
        assert ns == "8" and seed == "1"
        assert math.isfinite(float(best_mean)) and math.isfinite(float(best)), r.stdout
        assert float(best) >= float(best_mean)
    assert (tmp_path / "results.csv").is_file() and (tmp_path / "best_policy_ns8_seed1.json").is_file()
    assert "greedy vbar" in r.stderr  # progress goes to stderr, not into the table


def test_help_names_the_options():
    """--help lists the command line the docs give."""
    pytest.importorskip("torch")
    r = run_script("--help")
    assert r.returncode == 0, r.stderr
    for option in ("--suckers", "--seeds", "--steps", "--num-envs", "--out", "--smoke"):
        assert option in r.stdout
