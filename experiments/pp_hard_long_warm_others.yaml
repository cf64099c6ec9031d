# Predator-Prey hard, the other two methods of Table 5 with the recipe of
# experiments/pp_hard_long_warm.yaml (7200 updates, the rate falling linearly from 1e-3 to 1e-4,
# the gates held open and untrained for the first 3600 updates), so that the hard column has one
# schedule for every method, as the easy and medium ones do. Until these runs the hard 1-round
# and CommNet cells came from Table 5 (experiments/pp_table5.yaml: 450 updates at a constant
# rate, no gate warm-up: 77.31 ± 1.35 and 79.93 ± 0.02 steps; paper 41.67 and 76.5).
# CommNet has no gates: for it only the budget and the rate schedule change. Session 26's
# machine, two runs at once: 0.7 s per update for 1-round, 0.86 s for CommNet (1.4-1.7 hours
# per run), resumable: commit a stopped run's checkpoint.
# Results (sessions 26-28): 1-round 60.38 ± 8.30 steps over 3 seeds (58.13, 47.26, 75.75);
# CommNet 78.97 ± 0.41 over 3 seeds (79.55, 78.17, 79.20) (results/predator_prey.md, "The other
# hard methods with the same recipe"; the spec's report: results/pp_hard_long_warm_others/).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_long_warm_others.yaml
#   python3 scripts/pp_table.py results/runs/pp_hard_long_warm_others
out: results/runs/pp_hard_long_warm_others
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net_tarmac
    config: configs/pp/hard_ic3net_tarmac.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, train.lr_final=0.0001]
  - name: hard_commnet
    config: configs/pp/hard_commnet.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.lr_final=0.0001]
