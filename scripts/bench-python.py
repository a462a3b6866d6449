#!/usr/bin/env python3
"""Speed of the crawlerlab Python module, against the C++ engine measured in the same run.

    PYTHONPATH=build/python python3 scripts/bench-python.py [--build build] [--seconds 2]

Prints crawler-steps per second of CrawlerBatch.step for n = 1, 16, 256 at Ns = 12 (one Python
call steps n crawlers), the time of one Crawler.step call from Python (its overhead over the
engine's own step), and BM_EngineStep/12 and BM_StraightforwardStep/12 from `crawlerlab bench`.
"""
import argparse
import json
import os
import subprocess
import time

import numpy as np

import crawlerlab


def rate(fn, work, seconds):
    """work units per second of fn(), timed over at least `seconds`."""
    fn()
    n, t0 = 0, time.perf_counter()
    while True:
        fn()
        n += 1
        t = time.perf_counter() - t0
        if t >= seconds:
            return n * work / t


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--seconds", type=float, default=2.0)
    a = ap.parse_args()
    ns = 12
    rng = np.random.default_rng(0)
    out = {}
    for n in (1, 16, 256):
        b = crawlerlab.CrawlerBatch(n, ns)
        actions = rng.integers(0, 2, size=(n, ns), dtype=np.uint8)
        out[f"CrawlerBatch(n={n}).step"] = rate(lambda: b.step(actions), n, a.seconds)
    c = crawlerlab.Crawler(ns)
    act = rng.integers(0, 2, size=ns, dtype=np.uint8)
    per_call = 1.0 / rate(lambda: c.step(act), 1, a.seconds)
    bench = subprocess.run([os.path.join(a.build, "ui", "crawlerlab"), "bench", "--json", "--min-time", "0.5",
                            "--filter", "BM_(EngineStep|StraightforwardStep)/12$"], capture_output=True, text=True, check=True)
    cxx = {r["name"]: r["steps_per_second"] for r in json.loads(bench.stdout)["benchmarks"]}
    engine, plain = cxx["BM_EngineStep/12"], cxx["BM_StraightforwardStep/12"]
    for k, v in out.items():
        print(f"{k:32s} {v / 1e6:8.2f} M crawler-steps/s  ({v / engine:.2f}x BM_EngineStep/12, {v / plain:.2f}x BM_StraightforwardStep/12)")
    print(f"{'Crawler.step (one call)':32s} {per_call * 1e9:8.0f} ns per call; the engine's step alone: {1e9 / engine:.0f} ns "
          f"(overhead {per_call * 1e9 - 1e9 / engine:.0f} ns)")
    print(f"{'BM_EngineStep/12':32s} {engine / 1e6:8.2f} M steps/s (engine step + reference-hive policy)")
    print(f"{'BM_StraightforwardStep/12':32s} {plain / 1e6:8.2f} M steps/s")


if __name__ == "__main__":
    main()
