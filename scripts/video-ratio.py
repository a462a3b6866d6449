#!/usr/bin/env python3
"""The video command against x264 alone on the very same frames (docs/performance.md).

Makes the frames once: the command with --crf 0 (lossless yuv420p), decoded to raw YUV by
ffmpeg. Then each round runs ffmpeg's x264 alone on those frames (docs/performance.md's command: the
same preset, CRF, threads and keyframe interval as the video sink), then each program's video
command, one after the other, and times each as a whole (wall and CPU of the process and its
children). It prints every round, then per program the median wall time, the median CPU time
and the median and range of its ratio to x264's wall time in the same round, and the MP4's md5
(the bytes must be the same in every round). The machine is shared: read the ratios.

    python3 scripts/video-ratio.py [--rounds 9] [--exe build/ui/crawlerlab] [--exe OTHER ...]
"""
import argparse
import hashlib
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

VIDEO = ["video", "--policy", "reference-hive", "--suckers", "12", "--seconds", "10", "--fps", "30",
         "--size", "1280x720"]
X264 = ["-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-threads", "2", "-g", "60"]


def timed(cmd):
    """Runs cmd (output discarded); returns (wall seconds, CPU seconds of it and its children)."""
    before = os.times()
    t0 = time.perf_counter()
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    after = os.times()
    if r.returncode != 0:
        sys.exit(f"video-ratio: {' '.join(cmd)} failed (exit {r.returncode}):\n{r.stderr}")
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return wall, cpu


def md5(path):
    with open(path, "rb") as f:
        return hashlib.md5(f.read()).hexdigest()[:8]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--exe", action="append", help="a crawlerlab program (repeat to compare builds; "
                    "default build/ui/crawlerlab)")
    ap.add_argument("--rounds", type=int, default=9, help="rounds to take the median of (default 9)")
    a = ap.parse_args()
    exes = a.exe or ["build/ui/crawlerlab"]
    if a.rounds < 1:
        print("video-ratio: --rounds: must be a positive integer", file=sys.stderr)
        return 2
    for e in exes:
        if not (os.path.isfile(e) and os.access(e, os.X_OK)):
            print(f"video-ratio: --exe: {e} is not an executable program", file=sys.stderr)
            return 2
    if not shutil.which("ffmpeg"):
        print("video-ratio: ffmpeg is not installed (apt-get install ffmpeg)", file=sys.stderr)
        return 2

    with tempfile.TemporaryDirectory(prefix="crawlerlab-video-ratio-") as tmp:
        lossless, raw = os.path.join(tmp, "lossless.mp4"), os.path.join(tmp, "raw.yuv")
        print("video-ratio: making the frames (lossless, then raw yuv420p)", file=sys.stderr)
        timed([exes[0], *VIDEO, "--crf", "0", "--out", lossless])
        timed(["ffmpeg", "-loglevel", "error", "-y", "-i", lossless, "-f", "rawvideo", "-pix_fmt", "yuv420p", raw])
        x264_cmd = ["ffmpeg", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "yuv420p", "-s", "1280x720",
                    "-r", "30", "-i", raw, *X264, os.path.join(tmp, "x264.mp4")]
        rows = []
        for r in range(a.rounds):
            x = timed(x264_cmd)
            row = {"x264": x}
            line = f"round {r + 1}: x264 {x[0]:.2f} s"
            for i, e in enumerate(exes):
                out = os.path.join(tmp, f"v{i}.mp4")
                row[e] = timed([e, *VIDEO, "--out", out]) + (md5(out),)
                line += f" | {e} {row[e][0]:.2f} s ({row[e][0] / x[0]:.2f}x) md5 {row[e][2]}"
            rows.append(row)
            print(line, file=sys.stderr)

    xs = [row["x264"] for row in rows]
    print(f"| program | wall, median | CPU, median | / x264 alone: median (range) | md5 |")
    print("|---|---|---|---|---|")
    print(f"| x264 alone | {statistics.median(w for w, _ in xs):.2f} s | {statistics.median(c for _, c in xs):.2f} s | 1.00 | |")
    for e in exes:
        walls = [row[e][0] for row in rows]
        cpus = [row[e][1] for row in rows]
        ratios = [row[e][0] / row["x264"][0] for row in rows]
        sums = sorted({row[e][2] for row in rows})
        print(f"| `{e}` | {statistics.median(walls):.2f} s | {statistics.median(cpus):.2f} s | "
              f"{statistics.median(ratios):.2f}x ({min(ratios):.2f}-{max(ratios):.2f}) | {', '.join(sums)} |")
    print(f"\n{a.rounds} rounds; each: x264 alone, then {', '.join(exes)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
