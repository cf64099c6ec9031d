#!/usr/bin/env bash
# Runs (or resumes) every table's sweep one after the other, then writes each table's report.
# Every sweep is resumable, so running this again after an interruption (Ctrl-C, a reboot, the
# end of a session) carries on where it stopped; finished runs are skipped.
# Usage: scripts/tables.sh [SPEC ...]   (default: all specs below, in this order)
# The tarmac binary is $TARMAC (default ./build/tarmac); extra sweep flags in $SWEEP_FLAGS
# (e.g. SWEEP_FLAGS="--jobs 1 --threads 1").
set -euo pipefail
cd "$(dirname "$0")/.."
tarmac=${TARMAC:-./build/tarmac}
specs=("$@")
if [ ${#specs[@]} -eq 0 ]; then
  specs=(experiments/shapes_table2.yaml experiments/pp_table5.yaml experiments/house_table4.yaml
         experiments/house_curriculum.yaml experiments/tj_hard.yaml experiments/tj_fig3.yaml)
fi
for spec in "${specs[@]}"; do
  echo "[tables] $(date -u +%FT%TZ) sweep $spec"
  # shellcheck disable=SC2086
  "$tarmac" sweep --spec "$spec" ${SWEEP_FLAGS:-}
done
echo "[tables] $(date -u +%FT%TZ) reports"
report() { "$tarmac" report "$@" > /dev/null; }
for spec in "${specs[@]}"; do
  case "$spec" in
    *shapes_table2.yaml)
      report results/runs/shapes/*/seed_* --out results/shapes --paper-file experiments/paper_shapes.yaml
      python3 scripts/shapes_table.py > results/shapes_table2.md ;;
    *pp_table5.yaml)
      for s in easy medium hard; do
        report results/runs/pp/${s}_*/seed_* --out results/pp_$s --metric steps_taken \
          --curve-metric env_steps_taken --paper-file experiments/paper_pp.yaml
      done
      python3 scripts/pp_table.py results/runs/pp > results/pp_table5.md ;;
    *house_table4.yaml)
      report results/runs/house/*/seed_* --out results/house --paper-file experiments/paper_house.yaml
      report results/runs/house/*/seed_* --out results/house_steps --metric steps_taken \
        --curve-metric env_steps_taken
      report results/runs/house/*/seed_* --out results/house_arrived --metric arrived_frac \
        --curve-metric env_arrived_frac
      python3 scripts/house_table.py results/runs/house > results/house/table4.md ;;
    *house_curriculum.yaml)
      report results/runs/house_curriculum/*/seed_* --out results/house_curriculum \
        --paper-file experiments/paper_house.yaml
      python3 scripts/house_table.py results/runs/house_curriculum > results/house_curriculum/table4.md ;;
    *tj_hard.yaml)
      report results/runs/tj_hard/*/seed_* --out results/tj_hard --paper-file experiments/paper_tj_hard.yaml ;;
    *tj_fig3.yaml)
      # Value size 32 is the default config: the hard sweep's seed-1 TarMAC runs. The report
      # lists groups in the order of their first run, hence the runs by rounds, then value size.
      fig3=()
      for r in 1 2; do
        for v in 1 4 16 32 64; do
          if [ $v = 32 ]; then fig3+=(results/runs/tj_hard/tarmac$r/seed_1)
          else fig3+=(results/runs/tj_fig3/tarmac${r}_v$v/seed_1); fi
        done
      done
      report "${fig3[@]}" --out results/tj_fig3 --group-by model.value_dim,model.rounds \
        --xy-plot model.value_dim,model.rounds ;;
  esac
done
echo "[tables] $(date -u +%FT%TZ) done"
