# Predator-Prey medium, the other three methods of Table 5 with the recipe of
# experiments/pp_medium_long_warm.yaml (6000 updates, the rate falling linearly from 1e-3 to 1e-4,
# the gates held open and untrained for the first 3000 updates), so the medium column has one
# schedule for every method, as the easy one does (experiments/pp_easy_lr.yaml). CommNet has no
# gates: for it only the budget and the rate schedule change. About 25-30 min of one core per run.
# Result, 3 seeds (sessions 20-23): IC3Net + TarMAC 14.15 ± 0.31 steps, IC3Net 17.78 ± 1.15,
# CommNet 22.89 ± 0.58 (paper 12.74, 13.0, 13.1), the paper's order on every seed
# (results/predator_prey.md, "The same recipe for the other medium methods").
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_medium_long_warm_others.yaml
#   python3 scripts/pp_table.py results/runs/pp_medium_long_warm_others
out: results/runs/pp_medium_long_warm_others
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: medium_ic3net_tarmac
    config: configs/pp/medium_ic3net_tarmac.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3000, train.lr_final=0.0001]
  - name: medium_ic3net
    config: configs/pp/medium_ic3net.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3000, train.lr_final=0.0001]
  - name: medium_commnet
    config: configs/pp/medium_commnet.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.lr_final=0.0001]
