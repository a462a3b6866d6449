#!/usr/bin/env bash
# Installs the dependencies, builds CrawlerLab and runs the whole test suite (CTest, under a
# virtual X display for the window tests). This is the README's test command and CI's.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh >/tmp/crawlerlab-install.log 2>&1 || { cat /tmp/crawlerlab-install.log; exit 1; }
# First the build without the renderer (engine, learning, and the commands that need no GL),
# and its tests, with no display at all.
cmake -S . -B build-norender -DCMAKE_BUILD_TYPE=Release -DCRAWLERLAB_BUILD_RENDER=OFF
cmake --build build-norender -j"$(nproc)"
(cd build-norender && env -u DISPLAY ctest --output-on-failure --no-label-summary -j"$(nproc)")
# Then the full build.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
cd build
# No label summary: the run ends with CTest's "N% tests passed" line and its total time.
exec xvfb-run -a ctest --output-on-failure --no-label-summary -j"$(nproc)"
