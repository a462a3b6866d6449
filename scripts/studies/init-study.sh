#!/usr/bin/env bash
# Issue 14, item 0: trains distributed and cc over seeds with both initial Q values
# (--init shared, the authors' code, and --init independent, the former default), full protocol
# of docs/model.md ("Training protocol"), and writes one row per run and one per cell (median and range over
# seeds) with scripts/studies/init-study-table.py.
#
#   scripts/studies/init-study.sh [OUT] [SEEDS] [JOBS]
#     OUT    output folder (default out/init-study); runs/ holds one run folder per training
#     SEEDS  seeds, space separated (default "1 2 3 4 5")
#     JOBS   trainings at a time (default 2)
#   CELLS="distributed:0:12 cc:2:10" picks the cells (arch:K:Ns, K 0 for distributed); cc K=2
#     cannot split 15 suckers, "cc:3:15" is Fig. 3's centralised point there.
#   CRAWLERLAB=path/to/crawlerlab picks the binary (default build/ui/crawlerlab).
#
# Resumable: a finished run (summary.json present) is skipped, an interrupted one resumed, so
# the same command continues a study that was stopped. The tables of REPRODUCTION.md's section
# on the initial values are OUT/runs.csv and OUT/cells.csv, copied to docs/studies/init-study/.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/init-study}
seeds=${2:-1 2 3 4 5}
jobs=${3:-2}
bin=${CRAWLERLAB:-build/ui/crawlerlab}
cells=${CELLS:-distributed:0:10 distributed:0:12 distributed:0:15 cc:2:10 cc:2:12}
mkdir -p "$out/runs"

# One line per training: arch K Ns init seed. Seeds outermost, so that a study cut short has
# every cell at its first seeds.
list=$(for seed in $seeds; do for cell in $cells; do for init in shared independent; do
  IFS=: read -r arch k ns <<<"$cell"
  echo "$arch $k $ns $init $seed"
done; done; done)

train_one() {
  local arch=$1 k=$2 ns=$3 init=$4 seed=$5
  local name="$arch-ns$ns$([ "$k" -gt 0 ] && echo "-k$k")-$init-seed$seed"
  local dir="$out/runs/$name"
  [ -f "$dir/summary.json" ] && return 0
  local start=$SECONDS
  if [ -f "$dir/checkpoint.bin" ]; then
    "$bin" train --resume "$dir" --json >"$dir.json" 2>"$dir.log"
  else
    rm -rf "$dir"
    local centres=()
    [ "$k" -gt 0 ] && centres=(--centers "$k")
    "$bin" train --arch "$arch" "${centres[@]}" --suckers "$ns" --seed "$seed" --init "$init" --out "$dir" --json \
      >"$dir.json" 2>"$dir.log"
  fi
  echo "$name: $((SECONDS - start)) s" >&2
}
export -f train_one
export out bin

study_start=$SECONDS
echo "$list" | xargs -P "$jobs" -L 1 bash -c 'train_one "$@"' _
echo "study: $((SECONDS - study_start)) s of wall time, $jobs at a time" >&2
python3 scripts/studies/init-study-table.py "$out/runs" "$out"
