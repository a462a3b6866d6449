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
cc-hive with one sucker per centre, --centers 12), and prints each one's median wall time and
its median ratio to one seed's in the same round.

    python3 scripts/speed-table.py [--exe build/ui/crawlerlab] [--rounds 5] [--min-time 0.3] [--paired]
    python3 scripts/speed-table.py --ensembles [--rounds 3] [--archs hive,distributed,cc,cc-hive]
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
                    help="with --ensembles: the architectures, of hive, distributed, cc, cc-hive (the last two with "
                         "one sucker per centre; default hive,distributed)")
    a = ap.parse_args()
    if a.rounds < 1:
        ap.error("--rounds: must be >= 1")
    if a.ensembles:
        archs = [x for x in a.archs.split(",") if x]
        if not archs or any(x not in ("hive", "distributed", "cc", "cc-hive") for x in archs):
            ap.error("--archs: some of hive, distributed, cc and cc-hive, comma-separated")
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
