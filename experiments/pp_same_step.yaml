# Predator-Prey IC3Net + TarMAC 2-round with same-step rounds (model.round_timing: same_step; the
# easy config sets it, medium and hard keep next_step, which measured better on medium): round 2
# hears this step's observations, as in IC3Net's comm passes. The budgets and gate warm-ups of experiments/pp_{easy,medium}_warm.yaml and
# pp_hard_warm.yaml (5000, 1500 and 1800 updates), so each row compares with the next_step row
# of those specs. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_same_step.yaml
# Table:  python3 scripts/pp_table.py results/runs/pp_same
out: results/runs/pp_same
jobs: 2
order: configs
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, model.round_timing=same_step, train.lr_final=-1]
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=1800, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=900, model.round_timing=same_step, train.lr_final=-1]
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750, model.round_timing=same_step, train.lr_final=-1]
