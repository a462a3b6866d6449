#!/usr/bin/env python3
"""The README's speed table, from `crawlerlab bench --json` and nothing else.

Runs the engine, lanes, training and evaluation benchmarks ROUNDS times (each round one
`crawlerlab bench --json` call, so every benchmark of a round shares the machine's state of the
moment), and prints a Markdown table: the median of each figure, its range, and its median
ratio to BM_StraightforwardStep/12 of the same round, the baseline every speed figure is
compared with. The machine is shared: read the ratios, not the absolute figures.

With --paired, each benchmark of a round is instead run in a call of its own together with its
baseline (one call, the two adjacent in time): where the machine's speed swings within the
seconds a round takes, a ratio of two figures measured far apart in the round swings with it.

With --ensembles, it times whole `train` processes instead, the paper's full protocol at
Ns = 12 on one core, alternated in each round: one seed, `--seeds 8` (the seeds in lanes) and
`--seeds 8 --lanes 1` (one after another), for hive and distributed (and, with --archs, cc and
cc-hive with one sucker per centre, --centers 12, and central, whose round takes a quarter of an
hour), and prints each one's median wall time and its median ratio to one seed's in the same
round.

With --processes, it times the whole processes the speed targets name, each right after
BM_StraightforwardStep/12 in a call of its own: `simulate --policy reference-hive --suckers 12`
(its measured and idle steps over the process's wall time) and `train --arch hive --suckers 12`
(its learning steps, from summary.json, over the process's wall time, start, exploration and
evaluation included). It prints every round's ratios, then each one's median and range and
whether it met its target (simulate >= 8.8x, hive training >= 3.1x) in every round. The video's
target has a script of its own, scripts/video-ratio.py.

    python3 scripts/speed-table.py [--exe build/ui/crawlerlab] [--rounds 5] [--min-time 0.3] [--paired]
    python3 scripts/speed-table.py --ensembles [--rounds 3] [--archs hive,distributed,cc,cc-hive,central]
    python3 scripts/speed-table.py --processes [--rounds 5] [--simulate-steps 50000000]
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

FILTER = ("BM_(EngineStep|SimulateStep|LanesStep|StraightforwardStep)/(5|12|30)$|BM_Train[A-Za-z0-9]+/(12|15)$"
          "|BM_HiveUpdates/12$|BM_EvalPolicies[A-Za-z]+/12$")
BASE = "BM_StraightforwardStep/12"


def figure(b):
    """The benchmark's rate: steps (or policies) per second."""
    for key in ("steps_per_second", "policies_per_second"):
        if key in b:
            return key, b[key]
    raise KeyError(f"{b['name']}: no rate counter")


def ensembles(exe, rounds, archs):
    """The --ensembles table: whole trainings timed, alternated within each round."""
    ways = [("one seed", []), ("8 seeds in lanes", ["--seeds", "8"]), ("8 seeds alone", ["--seeds", "8", "--lanes", "1"])]
    walls = {}  # (arch, way) -> wall seconds per round
    peaks = {}  # (arch, way) -> peak resident kB per round
    for r in range(rounds):
        for arch in archs:
            for name, extra in ways:
                print(f"round {r + 1}/{rounds}: {arch}, {name}", file=sys.stderr)
                out = tempfile.mkdtemp(prefix="crawlerlab-ensemble-")
                try:
                    centres = ["--centers", "12"] if arch in ("cc", "cc-hive") else []
                    cmd = ["taskset", "-c", "0", exe, "train", "--arch", arch, "--suckers", "12", "--seed", "1",
                           "--out", os.path.join(out, "run" if not extra else "runs")] + centres + extra
                    t0 = time.monotonic()
                    res = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, capture_output=True, text=True, check=True)
                    walls.setdefault((arch, name), []).append(time.monotonic() - t0)
                    peaks.setdefault((arch, name), []).append(int(res.stderr.strip().splitlines()[-1]))
                finally:
                    shutil.rmtree(out, ignore_errors=True)
    print("| training, Ns = 12, full protocol, one core | median wall time (range) | / one seed, same round | peak memory |")
    print("|---|---|---|---|")
    for arch in archs:
        one = walls[(arch, "one seed")]
        for name, _ in ways:
            w = walls[(arch, name)]
            ratio = statistics.median(x / o for x, o in zip(w, one))
            label = f"{arch} K = 12" if arch in ("cc", "cc-hive") else arch
            print(f"| {label}, {name} | {statistics.median(w):.1f} s ({min(w):.1f}-{max(w):.1f}) | {ratio:.2f}x | "
                  f"{statistics.median(peaks[(arch, name)]) / 1024:.0f} MB |")
    print(f"\n{rounds} rounds of `{exe} train` under taskset -c 0", file=sys.stderr)


# The whole-process targets: (name, minimum ratio to the baseline).
PROCESS_TARGETS = {"simulate": 8.8, "train hive": 3.1}


def processes(exe, rounds, min_time, simulate_steps):
    """The --processes table: whole processes against the baseline measured just before each."""
    def base_rate():
        out = subprocess.run([exe, "bench", "--json", "--min-time", min_time, "--filter", f"^{BASE}$"],
                             capture_output=True, text=True, check=True).stdout
        return figure(json.loads(out)["benchmarks"][0])[1]

    def timed(cmd):
        t0 = time.monotonic()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, check=True)
        return time.monotonic() - t0

    ratios = {name: [] for name in PROCESS_TARGETS}
    for r in range(rounds):
        base = base_rate()
        # `simulate` idles 1000 steps before the measured ones: both are engine steps.
        wall = timed([exe, "simulate", "--policy", "reference-hive", "--suckers", "12",
                      "--steps", str(simulate_steps)])
        ratios["simulate"].append((simulate_steps + 1000) / wall / base)
        base_train = base_rate()
        out = tempfile.mkdtemp(prefix="crawlerlab-processes-")
        try:
            wall = timed([exe, "train", "--arch", "hive", "--suckers", "12", "--seed", "1",
                          "--out", os.path.join(out, "run")])
            with open(os.path.join(out, "run", "summary.json")) as f:
                steps = json.load(f)["learning_steps"]
        finally:
            shutil.rmtree(out, ignore_errors=True)
        ratios["train hive"].append(steps / wall / base_train)
        print(f"round {r + 1}/{rounds}: simulate {ratios['simulate'][-1]:.2f}x, "
              f"train hive {ratios['train hive'][-1]:.2f}x", file=sys.stderr)
    print(f"| process, Ns = 12 | / `{BASE}` just before: median (range) | target | met in every round |")
    print("|---|---|---|---|")
    for name, target in PROCESS_TARGETS.items():
        x = ratios[name]
        met = "yes" if min(x) >= target else f"no ({sum(v < target for v in x)} of {len(x)} below)"
        print(f"| {name} | {statistics.median(x):.2f}x ({min(x):.2f}-{max(x):.2f}) | >= {target}x | {met} |")
    print(f"\n{rounds} rounds; simulate --steps {simulate_steps}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exe", default="build/ui/crawlerlab", help="the crawlerlab program")
    ap.add_argument("--rounds", type=int, default=5, help="bench runs to take the median of (default 5)")
    ap.add_argument("--min-time", default="0.3", help="seconds per benchmark per round (default 0.3)")
    ap.add_argument("--filter", default=FILTER, help="benchmarks to run (a regular expression)")
    ap.add_argument("--json", action="store_true", help="print the rounds' figures as JSON instead")
    ap.add_argument("--paired", action="store_true",
                    help="run each benchmark in a call of its own beside its baseline (slower, steadier ratios)")
    ap.add_argument("--ensembles", action="store_true",
                    help="time whole trainings of one seed and of 8 seeds (in lanes and alone) instead")
    ap.add_argument("--archs", default="hive,distributed",
                    help="with --ensembles: the architectures, of hive, distributed, cc, cc-hive (these two with "
                         "one sucker per centre) and central; default hive,distributed")
    ap.add_argument("--processes", action="store_true",
                    help="time the whole simulate and hive train processes the speed targets name instead")
    ap.add_argument("--simulate-steps", type=int, default=50_000_000,
                    help="with --processes: simulate's measured steps (default 50000000)")
    a = ap.parse_args()
    if a.rounds < 1:
        ap.error("--rounds: must be >= 1")
    if a.simulate_steps < 1:
        ap.error("--simulate-steps: must be >= 1")
    if a.ensembles and a.processes:
        ap.error("--ensembles and --processes: choose one")
    if a.processes:
        processes(a.exe, a.rounds, a.min_time, a.simulate_steps)
        return
    if a.ensembles:
        archs = [x for x in a.archs.split(",") if x]
        if not archs or any(x not in ("hive", "distributed", "cc", "cc-hive", "central") for x in archs):
            ap.error("--archs: some of hive, distributed, cc, cc-hive and central, comma-separated")
        ensembles(a.exe, a.rounds, archs)
        return

    def bench(flt):
        out = subprocess.run([a.exe, "bench", "--json", "--min-time", a.min_time, "--filter", flt],
                             capture_output=True, text=True, check=True).stdout
        return {b["name"]: b for b in json.loads(out)["benchmarks"]}

    def base_of(b):
        # Policies per second against one by one; steps per second against the plain kernel.
        return "BM_EvalPoliciesOneByOne/12" if figure(b)[0] == "policies_per_second" else BASE

    # rounds[r][name] = (benchmark, its baseline measured in the same call)
    rounds = []
    listing = None  # with --paired, the benchmarks the filter selects (a first whole call names them)
    for r in range(a.rounds):
        print(f"round {r + 1}/{a.rounds}", file=sys.stderr)
        if not a.paired:
            whole = bench(a.filter)
            rounds.append({n: (b, whole.get(base_of(b))) for n, b in whole.items()})
            continue
        listing = listing or bench(a.filter)
        paired, bases = {}, {}
        for n, b in listing.items():
            base = base_of(b)
            if n == base:
                continue
            pair = bench(f"^({base}|{n})$")  # names hold no regular-expression characters
            paired[n] = (pair[n], pair.get(base))
            bases.setdefault(base, pair.get(base))
        # A baseline's own figure: its first measurement of the round, or one call of its own.
        for n, b in listing.items():
            if n == base_of(b):
                own = bases.get(n) or bench(f"^{n}$")[n]
                paired[n] = (own, own)
        rounds.append({n: paired[n] for n in listing})
    if a.json:
        json.dump([{n: {"rate": figure(b)[1], "baseline": figure(base)[1] if base else None}
                    for n, (b, base) in r.items()} for r in rounds], sys.stdout, indent=1)
        print()
        return
    names = list(rounds[0])
    print(f"| benchmark | median | range | / `{BASE}` (evaluation: / one by one) |")
    print("|---|---|---|---|")
    for n in names:
        key, _ = figure(rounds[0][n][0])
        values = [figure(r[n][0])[1] for r in rounds if n in r]
        ratios = [figure(r[n][0])[1] / figure(r[n][1])[1] for r in rounds if n in r and r[n][1]]
        unit = "policies/s" if key == "policies_per_second" else "steps/s"
        scale, prefix = (1e3, "k") if key == "policies_per_second" else (1e6, "M")
        ratio = f"{statistics.median(ratios):.2f}" if ratios else "-"
        print(f"| `{n}` | {statistics.median(values) / scale:.3g} {prefix} {unit} | "
              f"{min(values) / scale:.3g}-{max(values) / scale:.3g} | {ratio} |")
    how = ", each benchmark beside its baseline" if a.paired else ""
    print(f"\n{a.rounds} rounds of `{a.exe} bench --json --min-time {a.min_time}`{how}", file=sys.stderr)


if __name__ == "__main__":
    main()
