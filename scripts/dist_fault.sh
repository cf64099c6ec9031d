#!/usr/bin/env bash
# Injects one fault into a 2-rank run of the tiny config and times how long the surviving rank
# takes to stop (docs/distributed.md, "Faults and timeouts").
# Usage: scripts/dist_fault.sh VICTIM_RANK SIGNAL [WHEN]
#   SIGNAL: -9 (dies) or -STOP (hangs); WHEN: "ckpt" (default: once the first checkpoint exists)
#   or a delay in seconds after both ranks were started (0: before they join).
# Needs ./build/tarmac (or TARMAC=path). Prints the survivor's exit code, time and error.
set -uo pipefail
cd "$(dirname "$0")/.."
tarmac=${TARMAC:-./build/tarmac}
victim=$1; sig=$2; when=${3:-ckpt}; survivor=$((1 - victim))
port=$((20000 + $$ % 20000))
out=$(mktemp -d)
pids=()
for r in 0 1; do
  "$tarmac" train --config configs/test/tiny.yaml --out "$out/run" --quiet train.updates=300 \
    --world-size 2 --rank "$r" --master "127.0.0.1:$port" --dist-timeout 5 2> "$out/err$r" &
  pids[$r]=$!
done
if [ "$when" = ckpt ]; then
  while [ ! -e "$out/run/checkpoint.pt" ]; do sleep 0.01; done
else
  sleep "$when"
fi
start=$(date +%s.%N)
kill "$sig" "${pids[$victim]}"
wait "${pids[$survivor]}"; rc=$?
end=$(date +%s.%N)
kill -9 "${pids[$victim]}" 2>/dev/null; wait 2>/dev/null
echo "rank $victim got $sig; rank $survivor exited with $rc after" \
  "$(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.2f", b - a}') s:" \
  "$(grep -h 'error:' "$out/err$survivor" | cut -c1-200)"
rm -rf "$out"
