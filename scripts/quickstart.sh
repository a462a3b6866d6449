#!/usr/bin/env bash
# Installs the dependencies, builds CrawlerLab and runs the default demo: train a hive crawler
# of 12 suckers, write a video and a kymograph into out/demo, print its speed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh >/tmp/crawlerlab-install.log 2>&1 || { cat /tmp/crawlerlab-install.log; exit 1; }
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
exec ./build/ui/crawlerlab demo --out out/demo
