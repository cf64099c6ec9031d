#!/usr/bin/env bash
# Re-runs the evaluations that models/README.md quotes for the shipped models and writes each
# one's JSON to models/evals/NAME.seedS[.episodesN].json, so every quoted number has its file.
# Usage: scripts/model_evals.sh   (the tarmac binary is $TARMAC, default ./build/tarmac)
set -euo pipefail
cd "$(dirname "$0")/.."
tarmac=${TARMAC:-./build/tarmac}
mkdir -p models/evals
run() {  # run NAME EPISODES SEED
  local out="models/evals/$1.seed$3.json"
  [ "$2" != 1000 ] && out="models/evals/$1.seed$3.episodes$2.json"
  echo "[model_evals] $1 --episodes $2 --seed $3 -> $out"
  "$tarmac" eval --checkpoint "models/$1.pt" --episodes "$2" --seed "$3" --json > "$out.tmp"
  mv "$out.tmp" "$out"
}
for s in 11 12 13 2024; do run tj_easy_tarmac 1000 $s; done
run tj_easy_tarmac 10000 777
for m in tj_hard_tarmac2 shapes50_rrgb_tarmac pp_hard_ic3net_tarmac2 pp_hard_ic3net_tarmac2_u7200 pp_hard_ic3net_tarmac2_more pp_hard_ic3net_tarmac2_more2_s3 pp_hard_ic3net_tarmac2_more3_s3 pp_hard_ic3net_tarmac2_lowlr_s1 pp_hard_ic3net_tarmac2_big_s3 pp_hard_ic3net_tarmac2_u1800 pp_hard_ic3net_tarmac2_u450 house_tarmac house_tarmac_s1 house_tarmac_u600; do
  for s in 11 12; do run $m 1000 $s; done
done
