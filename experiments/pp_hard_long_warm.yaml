# Predator-Prey hard at 4x the budget of experiments/pp_hard_warm.yaml: 7200 updates of 64
# episodes (27.3M environment steps on seed 1), the rate falling linearly from 1e-3 to 1e-4, and the
# gates held open and untrained for the first half of the run (3600 updates), the recipe of
# experiments/pp_medium_long_warm.yaml. On medium, a warm-up of 750 of 6000 updates left two
# seeds of three with their gates shut and their messages unused. At the constant rate and a
# warm-up of 900, hard seed 1 was still improving slowly when stopped at about 17M
# environment steps (IC3Net 70.04, 2-round 73.62 training steps; results/predator_prey.md,
# "Longer runs"). 2-round first; 1.6-1.9 hours of one core per run, so a run can span sessions:
# commit its checkpoint before stopping.
# Result, seed 1 (sessions 19-20): 2-round 45.90 steps, IC3Net 52.92 (paper 35.57 and 52.4), the
# 2-round model ahead in every window of training; now the recipe of configs/pp/hard_ic3net_tarmac2.yaml.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_long_warm.yaml
#   python3 scripts/pp_table.py results/runs/pp_hard_long_warm
out: results/runs/pp_hard_long_warm
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, model.round_timing=next_step, train.lr_final=0.0001]
  - name: hard_ic3net
    config: configs/pp/hard_ic3net.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, train.lr_final=0.0001]
