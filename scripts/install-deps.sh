#!/usr/bin/env bash
# Installs every Debian package CrawlerLab needs to build, test, render and encode.
# Safe to re-run; needs root (or sudo) and Debian's package mirror.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends \
  build-essential cmake pkg-config git ca-certificates \
  libeigen3-dev \
  libosmesa6-dev \
  libimgui-dev \
  libstb-dev \
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev \
  libglfw3-dev \
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  xvfb xauth ffmpeg \
  python3-glad
