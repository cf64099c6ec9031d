# Predator-Prey medium, four times the budget of experiments/pp_medium_warm.yaml: IC3Net + TarMAC
# 2-round (the paper's round timing, the best medium method there) and IC3Net, 6000
# updates (about 9M environment steps) with every gate held open for the first 750, as in the
# configs. At 1500 updates both were still improving (24.14 +- 1.83 and 26.16 +- 0.25 steps over
# 3 seeds; the paper: 12.74 for IC3Net + TarMAC, 13.0 for IC3Net). The schedules are constant,
# so the first 1500 updates repeat the runs of results/runs/pp_warm row for row. Session 18 ran
# seed 1 of both and seed 2 of the 2-round model (--seeds 2, stopped before IC3Net's seed 2).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_medium_long.yaml
#   python3 scripts/pp_table.py results/runs/pp_medium_long
out: results/runs/pp_medium_long
jobs: 1
order: seeds
seeds: [1, 2]
runs:
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750, model.round_timing=next_step, train.lr_final=-1]
  - name: medium_ic3net
    config: configs/pp/medium_ic3net.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750]
