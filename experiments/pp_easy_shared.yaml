# Predator-Prey easy, IC3Net + TarMAC 2-round trained on shared returns (train.mean_ratio=1: each
# agent's return is the mean of all agents' returns, IC3Net's setting without --ic3net, which its
# CommNet baseline uses) instead of individual ones (mean_ratio 0, IC3Net). A test of why the
# easy model levels off at 8.6-9.0 steps (paper 7.24): its predators gather on the prey as fast as
# the grid allows but search slowly, keeping close together (results/predator_prey.md, "Where the
# easy steps go"); on individual returns a predator is paid for its own arrival only, on shared
# ones for everyone's. Everything else is configs/pp/easy_ic3net_tarmac2.yaml (same-step rounds,
# 5000 updates, gates open for the first 2500, the rate falling to 1e-4), which takes 8.98,
# 8.95 and 8.90 steps on seeds 1-3 (results/runs/pp_tune/easy_lr_decay).
# Result, seed 1 (session 22): 9.31 steps, 97.9% success; its predators find the prey sooner
# (6.09 steps against 6.50) but stand farther apart when they do (results/predator_prey.md).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_shared.yaml --seeds 1
#   python3 scripts/pp_table.py results/runs/pp_easy_shared
out: results/runs/pp_easy_shared
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.mean_ratio=1, train.log_interval=50, train.checkpoint_interval=50]
