# Predator-Prey easy, IC3Net + TarMAC 2-round: the recipe of configs/pp/easy_ic3net_tarmac2.yaml
# (same-step rounds, gates held open for the first 2500 updates, the learning rate falling
# linearly from 1e-3 to 1e-4 over the run) for twice as long: 10000 updates, about 6M
# environment steps. At 5000 updates it takes 8.95 +- 0.03 steps over 3 seeds and its curves still
# fall at the end (experiments/pp_easy_tune.yaml, results/runs/pp_tune/easy_lr_decay); the paper
# reports 7.24. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_long.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_long
out: results/runs/pp_easy_long
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50]
