#!/usr/bin/env bash
# Installs dependencies and builds in ./build (scripts/setup.sh), then runs every test with CTest.
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
status=0
ctest --test-dir build --output-on-failure -j2 "$@" || status=$?
exit "$status"
