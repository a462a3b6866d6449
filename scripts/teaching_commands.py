#!/usr/bin/env python3
"""The commands of docs/teaching.md, as tests/python/test_teaching.py and
scripts/teaching-pictures.sh run them: one source, so the lesson, its test and its pictures
cannot drift apart.

The lesson's commands are the lines of its ```sh blocks; each is a `crawlerlab ...` line (a
comment may follow it; comment lines are skipped, and any other line is an error, so that a
block can never hide a command that is not run). A lab command (`crawlerlab ui`) opens a
window in class; run here it gets `--headless --frames N` so that it draws the same lab for a
few seconds without a display and writes its --screenshot.

    python3 scripts/teaching_commands.py [docs/teaching.md]    # prints them, as they are run
"""
import os
import shlex
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "teaching.md")
# Frames a lab command draws when it is run without a display: enough for a training run to
# show a few dozen episodes in its curves (the screenshot's point), a few seconds of CPU.
LAB_FRAMES = 150
# Options whose value is a file or folder the command writes.
OUTPUT_OPTIONS = ("--out", "-o", "--screenshot")


def commands(doc=DOC):
    """[(line number, argv)] for every command of the doc's ```sh blocks, in order; argv[0] is
    'crawlerlab'. Raises ValueError naming the line of anything else in such a block."""
    found, block = [], False
    with open(doc, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            text = line.strip()
            if text.startswith("```"):
                block = (text == "```sh") if not block else False
                continue
            if not block or not text or text.startswith("#"):
                continue
            argv = shlex.split(text, comments=True)
            if not argv or argv[0] != "crawlerlab":
                raise ValueError(f"{doc}:{n}: a ```sh block holds only crawlerlab commands (got: {text})")
            found.append((n, argv))
    return found


def as_run(argv):
    """The argv run for a doc command: a lab command without a display drawn headless."""
    if argv[1:2] == ["ui"] and "--headless" not in argv:
        argv = argv + ["--headless"] + ([] if "--frames" in argv else ["--frames", str(LAB_FRAMES)])
    return argv


def outputs(argv):
    """The files and folders a command names as its outputs (--out, -o, --screenshot). A lab
    command's --out is the folder of exports it writes only when asked to: not an output."""
    names = []
    for i, a in enumerate(argv[:-1]):
        if a in OUTPUT_OPTIONS and not (argv[1] == "ui" and a != "--screenshot"):
            names.append(argv[i + 1])
    return names


if __name__ == "__main__":
    for _, argv in commands(sys.argv[1] if len(sys.argv) > 1 else DOC):
        print(shlex.join(as_run(argv)))
