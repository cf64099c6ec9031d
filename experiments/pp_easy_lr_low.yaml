# Predator-Prey easy, IC3Net + TarMAC 2-round: the recipe of configs/pp/easy_ic3net_tarmac2.yaml
# (5000 updates, same-step rounds, gates open for the first 2500, the rate falling linearly to
# 1e-4) starting from half the rate, 5e-4 instead of IC3Net's 1e-3. With 10000 updates, whose rate
# is higher at every update, the runs learnt more slowly for the first 3.5M environment steps
# (experiments/pp_easy_long.yaml), so the starting rate may be too high for 64-episode updates.
# Seed 1 compares one to one with seed 1 of easy_lr_decay in experiments/pp_easy_tune.yaml (8.98
# steps). Result (session 18): 14.65 steps, so seeds 2 and 3 were not run.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_lr_low.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_lr_low
out: results/runs/pp_easy_lr_low
jobs: 1
order: seeds
seeds: [1]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.lr=0.0005]
