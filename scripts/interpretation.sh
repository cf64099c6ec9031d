#!/usr/bin/env bash
# Regenerates the interpretation figures (paper Figure 4) of a checkpoint: records evaluation
# episodes as replays, writes every figure (PNG + JSON) into OUT_DIR and renders one episode as a
# GIF there. Replays go to $REPLAY_DIR (default /tmp/replays/<name of OUT_DIR>).
# Usage: scripts/interpretation.sh CHECKPOINT OUT_DIR [EPISODES=1000] [SEED=11] [GIF_EPISODE=0]
# The tarmac binary is $TARMAC (default ./build/tarmac).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  sed -n '2,6p' "$0" >&2
  exit 2
fi
ckpt=$1
out=$2
episodes=${3:-1000}
seed=${4:-11}
gif_episode=${5:-0}
tarmac=${TARMAC:-./build/tarmac}
replays=${REPLAY_DIR:-/tmp/replays/$(basename "$out")}
"$tarmac" replay --checkpoint "$ckpt" --episodes "$episodes" --seed "$seed" --out "$replays" --force
"$tarmac" analyze "$replays" --figure all --out "$out"
printf -v name "episode_%04d" "$gif_episode"
"$tarmac" render "$replays/$name.jsonl" --out "$out/$name.gif"
