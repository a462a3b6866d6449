#!/usr/bin/env bash
# Installs the dependencies, builds CrawlerLab and runs the default demo into out/demo/:
# trains a hive crawler of 12 suckers (the paper's full protocol), renders a video and a
# kymograph of its best policy, and prints its crawling speed.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "== installing dependencies (apt-get; log in /tmp/crawlerlab-install.log)" >&2
bash scripts/install-deps.sh >/tmp/crawlerlab-install.log 2>&1 || { cat /tmp/crawlerlab-install.log; exit 1; }
echo "== building" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
lab=./build/ui/crawlerlab
out=out/demo
rm -rf "$out/hive-ns12"
mkdir -p "$out"
echo "== training a hive crawler of 12 suckers (about 10-20 s)" >&2
$lab train --arch hive --suckers 12 --seed 1 --out "$out/hive-ns12"
echo "== rendering $out/hive-ns12.mp4 and $out/hive-ns12-kymograph.png" >&2
$lab video --run "$out/hive-ns12" --suckers 12 --seconds 20 --out "$out/hive-ns12.mp4"
$lab kymograph --run "$out/hive-ns12" --suckers 12 --out "$out/hive-ns12-kymograph.png"
echo "== the learned policy's speed (1000 idle + 20000 steps)" >&2
$lab simulate --suckers 12 --policy "$out/hive-ns12/best_policy.json"
