#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, build folder build-fuzz) and runs each for
# FUZZ_SECONDS (default 30) on a copy of its seed corpus fuzz/corpus/NAME, so the repository is
# not modified. Exits nonzero when any target finds a crash, leak, sanitizer report or
# undocumented exception, printing the reproducer's path (rerun it: build-fuzz/fuzz/fuzz_NAME FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-30}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
generator=()
if command -v ninja >/dev/null; then generator=(-G Ninja); fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCRAWLERLAB_FUZZ=ON -DCRAWLERLAB_BUILD_TESTS=OFF -DCRAWLERLAB_BUILD_RENDER=OFF >/dev/null
cmake --build build-fuzz --target fuzzers -j"$(nproc)"

work="$(mktemp -d "${TMPDIR:-/tmp}/crawlerlab-fuzz.XXXXXX")"
findings="$PWD/build-fuzz/findings"
rm -rf "$findings"
mkdir -p "$findings"
failed=()
for exe in build-fuzz/fuzz/fuzz_*; do
  name="${exe##*/fuzz_}"
  corpus="$work/$name"
  mkdir -p "$corpus"
  if [ -d "fuzz/corpus/$name" ]; then cp -r "fuzz/corpus/$name/." "$corpus/"; fi
  # A checkpoint seed is a real one (a 4-sucker hive run stopped after half a second, 54 KB):
  # shorter inputs would never get past its checksum. Every other parser reads small files.
  max_len=4096
  if [ "$name" = checkpoint ]; then max_len=65536; fi
  echo "fuzz: $name for ${seconds}s ($(ls "$corpus" | wc -l) seeds)"
  # Reproducers land in build-fuzz/findings/NAME-crash-..., outside the temporary folder.
  # TMPDIR: the run-folder targets make their folder there, removed with the copy.
  if ! TMPDIR="$work" "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 \
      -artifact_prefix="$findings/$name-" "$corpus" >"$work/$name.log" 2>&1; then
    tail -n 60 "$work/$name.log"
    for f in "$findings/$name"-*; do
      [ -e "$f" ] && echo "fuzz: $name: reproducer $f (rerun: $exe $f)"
    done
    failed+=("$name")
  else
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$work/$name.log" | tail -n 1 || true
  fi
done
rm -rf "$work"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz: every target ran ${seconds}s without a finding"
