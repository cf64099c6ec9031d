# Predator-Prey easy with the paper's actor-critic (train.algo=a2c: a centralized critic reading
# every agent's GRU state) in place of IC3Net's REINFORCE with a per-agent baseline. The paper
# trains IC3Net + TarMAC with IC3Net's training details, so this is a test of why our easy
# 2-round model levels off at 8.6-9.0 steps (paper 7.24), not a recipe of the table: everything
# else is configs/pp/easy_ic3net_tarmac2.yaml (same-step rounds, 5000 updates, gates open for the
# first 2500, the rate falling to 1e-4, gamma 1, no entropy bonus), whose IC3Net trainer takes
# 8.98, 8.95 and 8.90 steps on seeds 1-3 (results/runs/pp_tune/easy_lr_decay).
# Result, seed 1 (session 22): 9.29 steps, 94.5% success (results/predator_prey.md).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_a2c.yaml --seeds 1
#   python3 scripts/pp_table.py results/runs/pp_easy_a2c
out: results/runs/pp_easy_a2c
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.algo=a2c, train.log_interval=50, train.checkpoint_interval=50]
