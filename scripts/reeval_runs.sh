#!/usr/bin/env bash
# Re-evaluates finished runs on more episodes: for each run directory, `tarmac eval` of its
# checkpoint.pt on EPISODES episodes of the run's own evaluation seed (eval.seed of config.yaml)
# replaces final_eval.json, and config.yaml's eval.episodes is set to EPISODES, so that the run
# directory is what training with eval.episodes=EPISODES writes (evaluation does not depend on the
# batch split; eval.greedy is honoured). The old final_eval.json is kept as
# final_eval.before_reeval.json.
# Usage: scripts/reeval_runs.sh EPISODES RUN_DIR...   (the binary is $TARMAC, default ./build/tarmac;
# $NUM_ENVS environments at once, default 100: faster than the configs' 20, same numbers)
set -euo pipefail
tarmac=${TARMAC:-"$(dirname "$0")/../build/tarmac"}
episodes=$1
shift
for dir in "$@"; do
  for f in checkpoint.pt config.yaml final_eval.json; do
    [ -f "$dir/$f" ] || { echo "[reeval] $dir: no $f (unfinished run?)" >&2; exit 1; }
  done
  seed=$(awk '/^eval:/{e=1; next} /^[^ ]/{e=0} e && $1=="seed:"{print $2}' "$dir/config.yaml")
  [ -n "$seed" ] || { echo "[reeval] $dir/config.yaml: no eval.seed" >&2; exit 1; }
  greedy=$(awk '/^eval:/{e=1; next} /^[^ ]/{e=0} e && $1=="greedy:"{print $2}' "$dir/config.yaml")
  flags=()
  [ "$greedy" = "true" ] && flags+=(--greedy)
  echo "[reeval] $dir: $episodes episodes, seed $seed ${flags[*]:-}" >&2
  "$tarmac" eval --checkpoint "$dir/checkpoint.pt" --episodes "$episodes" --seed "$seed" --json \
    --num-envs "${NUM_ENVS:-100}" --threads "${THREADS:-1}" "${flags[@]}" > "$dir/final_eval.json.tmp"
  [ -f "$dir/final_eval.before_reeval.json" ] ||
    cp "$dir/final_eval.json" "$dir/final_eval.before_reeval.json"
  mv "$dir/final_eval.json.tmp" "$dir/final_eval.json"
  awk -v n="$episodes" '/^eval:/{e=1; print; next} /^[^ ]/{e=0}
       e && $1=="episodes:"{sub(/episodes: .*/, "episodes: " n)} {print}' \
    "$dir/config.yaml" > "$dir/config.yaml.tmp"
  mv "$dir/config.yaml.tmp" "$dir/config.yaml"
done
