# Predator-Prey easy, IC3Net + TarMAC 2-round: the recipe of experiments/pp_easy_long.yaml (same-step
# rounds, gates open for the first 2500 updates, the rate falling from 1e-3 to 1e-4 over 10000
# updates) with a model twice as wide as the paper's: hidden 256 instead of 128, the key and value
# sizes unchanged. pp_easy_long takes 8.77 +- 0.12 steps over 3 seeds (paper 7.24), and its time is
# lost in the search for the prey (results/predator_prey.md, "Where the easy steps go"); this asks
# whether a larger model searches better. Result (sessions 29-30): 9.05, 8.88 and 8.77 steps on
# seeds 1-3 (8.90 +- 0.08) against 8.58, 8.75 and 8.98 for pp_easy_long (8.77 +- 0.12), so no
# gain (results/predator_prey.md, "A model twice as wide on easy"). About 0.21 s per update on one thread beside a
# second run (35 min per seed). Resumable. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_hidden256.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_hidden256
out: results/runs/pp_easy_hidden256
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2_h256
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [model.hidden=256, train.updates=10000, train.log_interval=50, train.checkpoint_interval=50]
