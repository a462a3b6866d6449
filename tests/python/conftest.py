"""pytest setup: the crawlerlab package from the build tree (CRAWLERLAB_BUILD_DIR, default
BUILD=build beside this repository's root) and the crawlerlab executable of the same build."""
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("CRAWLERLAB_BUILD_DIR", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))
EXE = os.path.join(BUILD, "ui", "crawlerlab")


def run_cli(*args):
    """Runs the crawlerlab executable; returns its stdout (fails the test on a nonzero exit)."""
    r = subprocess.run([EXE, *args], capture_output=True, text=True)
    assert r.returncode == 0, f"crawlerlab {' '.join(args)}: exit {r.returncode}\n{r.stderr}"
    return r.stdout


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def root():
    return ROOT


@pytest.fixture
def build_dir():
    return BUILD
