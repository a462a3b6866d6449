"""What the mechanism and exploration studies read from a sweep's run folders (docs/run-folder.md)."""
import csv
import json
import pathlib
import statistics
import subprocess
import tomllib

# A run "collapses" when a greedy policy of its first COLLAPSE_WITHIN exploration episodes plays
# below half the speed of the policy training ended with.
COLLAPSE_WITHIN = 10


def exploration_velocities(folder):
    """The greedy policy's speed at the end of each exploration episode (learning_curve.csv)."""
    with open(folder / "learning_curve.csv", newline="") as f:
        return [float(r["greedy_velocity"]) for r in csv.DictReader(f)
                if r["phase"] == "exploration" and r["greedy_velocity"] != ""]


def read_run(folder):
    """One complete run: its point, what training learned, what exploration stored, its cost."""
    summary = json.loads((folder / "summary.json").read_text())
    training = tomllib.loads((folder / "config.toml").read_text())["training"]
    trained = summary["training_policy_velocity"]
    if trained is None:
        raise SystemExit(f"{folder}: no training_policy_velocity (a run stored before it was recorded)")
    curve = exploration_velocities(folder)
    collapse = summary["collapse_episode"]
    with open(folder / "policies.csv", newline="") as f:
        counts = [int(r["multiplicity"]) for r in csv.DictReader(f)]
    return {
        "run": folder.name,
        "arch": summary["arch"],
        "suckers": summary["suckers"],
        "centers": summary["centers"],
        "exploration_alpha": training["exploration_alpha"],
        "exploration_epsilon": training["exploration_epsilon"],
        "seed": summary["seed"],
        "attempts": summary["attempts"],
        "converged": summary["converged"],
        "training_steps": summary["phases"]["training"]["steps"],
        "training_policy_velocity": trained,
        "best_half_mean": summary["best_half_mean"],
        "best_velocity": summary["best_velocity"],
        "unique_policies": summary["unique_policies"],
        "largest_multiplicity": max(counts),
        "collapse_episode": collapse if collapse is not None else "",
        "collapsed": collapse is not None and collapse <= COLLAPSE_WITHIN,
        # How much of the exploration plays below half of what training learned: a dip of one
        # episode and a lasting fall both set collapse_episode; this tells them apart.
        "share_below_half": sum(v < 0.5 * trained for v in curve) / len(curve),
        "exploration_median_velocity": statistics.median(curve),
    }


def read_runs(sweep):
    """Every complete run under SWEEP/runs, in name order; exits when there is none."""
    sweep = pathlib.Path(sweep)
    runs = [read_run(d) for d in sorted((sweep / "runs").iterdir()) if (d / "summary.json").is_file()]
    if not runs:
        raise SystemExit(f"{sweep}/runs: no complete run yet")
    return runs


def seed_index(sweep):
    """Run name -> seed index, from the sweep's summary.json."""
    doc = json.loads((pathlib.Path(sweep) / "summary.json").read_text())
    return {r["name"]: r["seed_index"] for r in doc["runs"]}


def quartiles(values):
    """(median, first quartile, third quartile) of a list, the quartiles as statistics.quantiles's
    inclusive method gives them (the median alone for one value)."""
    if len(values) == 1:
        return values[0], values[0], values[0]
    q1, q2, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return q2, q1, q3


def pulse_velocity(crawlerlab, suckers):
    """The pulse policy's speed at Ns = suckers, measured by `crawlerlab simulate`."""
    out = subprocess.run([str(crawlerlab), "simulate", "--policy", "pulse", "--suckers", str(suckers), "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["velocity"]
