#!/usr/bin/env bash
# Measures the training throughput of 2 local ranks against 1 rank (docs/distributed.md), in
# interleaved rounds so that the virtual machine's drift hits both alike. Each round runs, with one
# shard worker per process: 1 rank, 2 ranks under `tarmac launch`, and, as the machine's ceiling,
# two independent single-rank runs at the same time. Env-steps/s leave out the first update.
# Usage: scripts/dist_ratio.sh [ROUNDS=10] [UPDATES=30] [CONFIG=Traffic Junction hard, TarMAC 2 rounds]
# Run it on an idle machine. The tarmac binary is $TARMAC (default ./build/tarmac).
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-10}
updates=${2:-30}
config=${3:-}
tarmac=${TARMAC:-./build/tarmac}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [ -z "$config" ]; then
  config=$scratch/hard_tarmac2.yaml
  printf 'env:\n  name: traffic_junction\n  difficulty: hard\nmodel:\n  comm: tarmac\n  rounds: 2\n' \
    > "$config"
fi
args=(--config "$config" --quiet --force --threads 1 "train.updates=$updates"
      train.log_interval=1 "train.checkpoint_interval=$updates" eval.episodes=0)
rate() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "env_steps") s = i; if ($i == "wall_time_s") w = i } }
           NR == 2 { s0 = $s; w0 = $w } END { printf "%.1f", ($s - s0) / ($w - w0) }' "$1/metrics.csv"
}
for i in $(seq 1 "$rounds"); do
  "$tarmac" launch --nproc 1 -- train "${args[@]}" --out "$scratch/one" > /dev/null 2>&1
  "$tarmac" launch --nproc 2 -- train "${args[@]}" --out "$scratch/two" > /dev/null 2>&1
  "$tarmac" train "${args[@]}" --out "$scratch/a" > /dev/null 2>&1 &
  "$tarmac" train "${args[@]}" --out "$scratch/b" > /dev/null 2>&1
  wait
  awk -v one="$(rate "$scratch/one")" -v two="$(rate "$scratch/two")" \
      -v a="$(rate "$scratch/a")" -v b="$(rate "$scratch/b")" -v i="$i" 'BEGIN {
    printf "round %d: 1 rank %.0f env-steps/s | 2 ranks %.0f (x%.3f) | 2 independent runs %.0f + %.0f (x%.3f)\n",
           i, one, two, two / one, a, b, (a + b) / one }'
done
