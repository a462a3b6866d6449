"""The class of docs/teaching.md runs as written: every `crawlerlab` line of its ```sh blocks
(scripts/teaching_commands.py finds them), in order, in a fresh folder, with this build's
executable. A command fails the test on a nonzero exit or when a file it names (--out,
--screenshot) is missing afterwards. The lesson promises commands of under a minute each on a
2-core laptop; the whole test takes about 1-2 minutes on two cores."""
import os
import re
import subprocess
import sys
import time

import pytest

from conftest import EXE, ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import teaching_commands  # noqa: E402

DOC = teaching_commands.DOC
# A bound per command: a hang or a command far slower than the lesson promises fails here
# instead of stalling the suite (five times the minute, for a loaded CI machine).
COMMAND_TIMEOUT = 300


def _needs_renderer():
    r = subprocess.run([EXE, "video", "--help"], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("this build has no renderer: the lesson draws")


def test_the_lesson_is_found_and_covers_every_kind_of_picture():
    commands = teaching_commands.commands()
    kinds = {argv[1] for _, argv in commands}
    # The lesson's steps: videos, kymographs, strips, the lab, trainings and speeds.
    assert {"video", "kymograph", "strip", "ui", "train", "simulate"} <= kinds, kinds
    for n, argv in commands:
        if argv[1] in ("video", "kymograph", "strip", "ui", "train"):
            assert teaching_commands.outputs(argv), f"teaching.md:{n}: names no output: {' '.join(argv)}"


def test_every_picture_the_lesson_shows_is_made_by_one_of_its_commands():
    # Each image under images/teaching/ is a copy of a command's output (or a frame of a
    # video it writes: NAME-frame.png), so that scripts/teaching-pictures.sh can remake it.
    made = set()
    for _, argv in teaching_commands.commands():
        for out in teaching_commands.outputs(argv):
            base = os.path.basename(out)
            made.add(base)
            if base.endswith(".mp4"):
                made.add(base[:-4] + "-frame.png")
    with open(DOC, encoding="utf-8") as f:
        shown = re.findall(r"!\[[^\]]*\]\(images/teaching/([^)]+)\)", f.read())
    assert shown, "the lesson shows no picture"
    for name in shown:
        assert name in made, f"images/teaching/{name} is made by no command of the lesson"
        assert os.path.exists(os.path.join(ROOT, "docs", "images", "teaching", name)), \
            f"docs/images/teaching/{name} is missing: run bash scripts/teaching-pictures.sh"


def test_every_command_of_the_lesson_runs_and_writes_what_it_names(tmp_path):
    _needs_renderer()
    # The commands are written for the repository root: the specs they play are under videos/.
    os.symlink(os.path.join(ROOT, "videos"), tmp_path / "videos")
    env = dict(os.environ)
    env.pop("DISPLAY", None)  # the lab commands run headless whatever the machine has
    timings = []
    for n, argv in teaching_commands.commands():
        run = teaching_commands.as_run(argv)
        started = time.monotonic()
        r = subprocess.run([EXE] + run[1:], cwd=tmp_path, env=env, capture_output=True, text=True,
                           timeout=COMMAND_TIMEOUT, stdin=subprocess.DEVNULL)
        seconds = time.monotonic() - started
        timings.append((seconds, n, " ".join(argv)))
        assert r.returncode == 0, f"teaching.md:{n}: {' '.join(run)}: exit {r.returncode}\n{r.stderr[-2000:]}"
        for out in teaching_commands.outputs(argv):
            assert (tmp_path / out).exists(), f"teaching.md:{n}: {' '.join(run)} did not write {out}"
    # Shown with -s or on failure: which commands the lesson's time goes to.
    for seconds, n, text in sorted(timings, reverse=True)[:5]:
        print(f"{seconds:6.1f} s  teaching.md:{n}: {text}")
    print(f"{sum(t for t, _, _ in timings):6.1f} s  all {len(timings)} commands")
