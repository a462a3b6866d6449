#!/usr/bin/env bash
# Installs every Debian package CrawlerLab needs to build, test, render and encode, and for the
# sanitizer and fuzzing builds (clang, libFuzzer), cluster sweeps (Open MPI, Slurm), the Python
# module (pybind11, numpy, pytest, nbclient), the notebooks' plots and controls (matplotlib,
# ipywidgets), PyTorch for learners of one's own on crawlerlab.envs, profiling (perf), and the
# lab in a browser (emscripten and dpkg-dev, for scripts/build-web.sh; chromium, for its tests).
# Safe to re-run; needs root (or sudo) and Debian's package mirror.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake pkg-config git ca-certificates \
  libeigen3-dev zlib1g-dev \
  libosmesa6-dev \
  libimgui-dev \
  libstb-dev \
  libavcodec-dev libavformat-dev libavutil-dev \
  libglfw3-dev \
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  xvfb xauth ffmpeg \
  python3-glad \
  clang libclang-rt-14-dev \
  libopenmpi-dev openmpi-bin \
  slurm-wlm munge \
  pybind11-dev python3-dev python3-numpy python3-pytest python3-nbclient python3-nbformat python3-ipykernel \
  python3-matplotlib python3-ipywidgets python3-torch \
  python3-venv python3-pip python3-setuptools python3-wheel \
  linux-perf \
  emscripten dpkg-dev chromium
