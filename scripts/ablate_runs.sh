#!/usr/bin/env bash
# Message ablations of finished runs: for each run directory, `tarmac eval` of its checkpoint.pt
# with every message zeroed (eval_zero.json) and shuffled across episodes (eval_shuffle.json), on
# the episodes and seed of the run's own final evaluation (eval.episodes and eval.seed of
# config.yaml), so each file compares with final_eval.json. A file already there is kept; a run
# without communication (model.comm: none) is skipped.
# Usage: scripts/ablate_runs.sh RUN_DIR...   (the binary is $TARMAC, default ./build/tarmac)
set -euo pipefail
tarmac=${TARMAC:-"$(dirname "$0")/../build/tarmac"}
section_value() {  # section_value FILE SECTION KEY: KEY's value in the top-level SECTION
  awk -v s="$2:" -v k="$3:" '$0 ~ "^"s {e=1; next} /^[^ ]/{e=0} e && $1==k {print $2; exit}' "$1"
}
for dir in "$@"; do
  for f in checkpoint.pt config.yaml final_eval.json; do
    [ -f "$dir/$f" ] || { echo "[ablate] $dir: no $f (unfinished run?)" >&2; exit 1; }
  done
  if [ "$(section_value "$dir/config.yaml" model comm)" = "none" ]; then
    echo "[ablate] $dir: model.comm is none, no messages to ablate" >&2
    continue
  fi
  episodes=$(section_value "$dir/config.yaml" eval episodes)
  seed=$(section_value "$dir/config.yaml" eval seed)
  [ -n "$episodes" ] && [ -n "$seed" ] || { echo "[ablate] $dir/config.yaml: no eval.episodes or eval.seed" >&2; exit 1; }
  for mode in zero shuffle; do
    out="$dir/eval_$mode.json"
    [ -f "$out" ] && { echo "[ablate] $out exists, kept" >&2; continue; }
    echo "[ablate] $dir: messages $mode, $episodes episodes, seed $seed" >&2
    "$tarmac" eval --checkpoint "$dir/checkpoint.pt" --episodes "$episodes" --seed "$seed" --json \
      --ablate-messages "$mode" --threads "${THREADS:-1}" > "$out.tmp"
    mv "$out.tmp" "$out"
  done
done
