#!/usr/bin/env python3
"""Speed of the crawlerlab Python module, against the C++ engine measured in the same run.

    PYTHONPATH=build/python python3 scripts/bench-python.py [--build build] [--seconds 1] [--rounds 5]

At Ns = 12, with random actions drawn from numpy once (a pool of 64 arrays, cycled, so that
drawing them is not timed), in crawler-steps per second:
- CrawlerBatch(n).step for n = 1, 16, 256: the bare engine in lanes (no observation, reward or
  autoreset), one Python call stepping n crawlers;
- CrawlerVectorEnv(n).step for the same n and the three views: the environment, returning
  observations, rewards, terminations, truncations and infos; its ratio to the batch of the same
  n, the two alternated in every round (the median ratio and the lowest of the rounds);
- CrawlerEnv.step: one call that steps one crawler and returns (obs, reward, terminated,
  truncated, info), at Ns = 8 and 12;
- BM_EngineStep/12 and BM_StraightforwardStep/12 from `crawlerlab bench`, the C++ references.
Prints the machine's CPU and load first: the numbers hold for those conditions only.
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import crawlerlab
from crawlerlab.envs import CrawlerEnv, CrawlerVectorEnv

NS = 12
POOL = 64


def rate(step, pool, work, seconds):
    """work units per second of step(pool[k % POOL]) over at least `seconds`."""
    step(pool[0])
    k, t0 = 0, time.perf_counter()
    while True:
        for _ in range(16):
            step(pool[k % POOL])
            k += 1
        t = time.perf_counter() - t0
        if t >= seconds:
            return k * work / t


def conditions():
    """The CPU model, core count and load average: what the numbers were measured on."""
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{model}, {os.cpu_count()} cores, load average {load:.2f} at start"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build", help="the build folder holding ui/crawlerlab (default: build)")
    ap.add_argument("--seconds", type=float, default=1.0, help="seconds per measurement (default: 1)")
    ap.add_argument("--rounds", type=int, default=5, help="alternated rounds of batch and vector env (default: 5)")
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    print(f"conditions: {conditions()}; crawlerlab {crawlerlab.__version__}; Ns = {NS}; "
          f"{a.rounds} rounds of {a.seconds:g} s each")

    rows = []
    for n in (1, 16, 256):
        actions = [rng.integers(0, 2, size=(n, NS), dtype=np.uint8) for _ in range(POOL)]  # the batch's own dtype
        batch = crawlerlab.CrawlerBatch(n, NS)
        views = {"central": CrawlerVectorEnv(n, NS)}
        if n == 256:
            views["suckers"] = CrawlerVectorEnv(n, NS, view="suckers")
            views["centers"] = CrawlerVectorEnv(n, NS, view="centers", centers=3)
        centre_actions = [rng.integers(0, 16, size=(n, 3)) for _ in range(POOL)]
        rates = {"batch": []}
        for view, env in views.items():
            env.reset(seed=0)
            rates[view] = []
        for _ in range(a.rounds):
            rates["batch"].append(rate(batch.step, actions, n, a.seconds))
            for view, env in views.items():
                rates[view].append(rate(env.step, centre_actions if view == "centers" else actions, n, a.seconds))
        b = statistics.median(rates["batch"])
        rows.append((f"CrawlerBatch(n={n}).step", b, None))
        for view in views:
            ratios = [v / r for v, r in zip(rates[view], rates["batch"])]
            rows.append((f"CrawlerVectorEnv(n={n}, {view}).step", statistics.median(rates[view]),
                         (statistics.median(ratios), min(ratios))))

    singles = {}
    for ns in (8, 12):
        env = CrawlerEnv(ns, max_steps=10**9)
        env.reset(seed=0)
        pool = [rng.integers(0, 2, size=ns, dtype=np.int8) for _ in range(POOL)]
        singles[ns] = statistics.median(rate(env.step, pool, 1, a.seconds) for _ in range(a.rounds))
    c = crawlerlab.Crawler(NS)
    act = [rng.integers(0, 2, size=NS, dtype=np.uint8) for _ in range(POOL)]
    per_call = 1.0 / rate(c.step, act, 1, a.seconds)

    bench = subprocess.run([os.path.join(a.build, "ui", "crawlerlab"), "bench", "--json", "--min-time", "0.5",
                            "--filter", "BM_(EngineStep|StraightforwardStep)/12$"], capture_output=True, text=True, check=True)
    cxx = {r["name"]: r["steps_per_second"] for r in json.loads(bench.stdout)["benchmarks"]}
    engine, plain = cxx["BM_EngineStep/12"], cxx["BM_StraightforwardStep/12"]
    for name, v, ratio in rows:
        extra = (f"  {ratio[0]:.2f}x the batch of the same n (lowest round {ratio[1]:.2f}x)" if ratio
                 else f"  ({v / engine:.2f}x BM_EngineStep/12)")
        print(f"{name:40s} {v / 1e6:8.2f} M crawler-steps/s{extra}")
    for ns, v in singles.items():
        print(f"{f'CrawlerEnv(suckers={ns}).step':40s} {v / 1e3:8.0f} k steps/s (one call: step, observation, reward, info)")
    print(f"{'Crawler.step (one call)':40s} {per_call * 1e9:8.0f} ns per call; the engine's step alone: {1e9 / engine:.0f} ns "
          f"(overhead {per_call * 1e9 - 1e9 / engine:.0f} ns)")
    print(f"{'BM_EngineStep/12':40s} {engine / 1e6:8.2f} M steps/s (engine step + reference-hive policy)")
    print(f"{'BM_StraightforwardStep/12':40s} {plain / 1e6:8.2f} M steps/s")


if __name__ == "__main__":
    main()
