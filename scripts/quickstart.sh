#!/usr/bin/env bash
# The main job: install, build, train TarMAC (1 round) on Traffic Junction easy with the shipped
# config, then evaluate it on 1000 fresh episodes. Usage: scripts/quickstart.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/quickstart_tj_easy_tarmac}"
scripts/setup.sh
./build/tarmac info
./build/tarmac train --config configs/tj/easy_tarmac1.yaml --out "$out" --force
./build/tarmac eval --checkpoint "$out/checkpoint.pt" --episodes 1000 --seed 2024
