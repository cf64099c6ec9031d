# Predator-Prey hard, IC3Net + TarMAC 2-round: does the gain of experiments/pp_hard_more.yaml
# (45.90 -> 43.06 steps over 3600 more updates, most of it in the search for the prey; training
# steps 43.19, 42.08, 42.19 over its last three 600-update windows against 45.10 in its first)
# go on? A new run starts from that run's final weights and optimizer state
# (models/pp_hard_ic3net_tarmac2_more.pt, the checkpoint of
# results/runs/pp_hard_more/hard_ic3net_tarmac2_more/seed_1) and trains 7200 updates more
# (about 20M environment steps) at the same constant rate (1e-4), its gates trained throughout.
# With it the model has seen about 56.5M environment steps; IC3Net's README recipe for hard is
# about 160M (2000 epochs x 10 updates x 16 processes x 500 steps).
# Resumable (commit its checkpoint with git add -f before stopping). 6740 s of one core beside a
# second run.
# Result (session 28): 42.74 steps (79.2% success; 76.10 with its messages zeroed, 76.63
# shuffled), 0.32 fewer than its start; 40.57 and 42.13 on evaluation seeds 11 and 12, against
# 43.03 and 42.28 (results/predator_prey.md, "7200 updates more again, for seeds 1, 2 and 3").
# Session 31 retrained it with --threads 2 (2713 s alone): the same final_eval.json byte for
# byte and the same metrics.csv but for the wall-clock columns; that checkpoint is committed
# (git add -f) as the start of experiments/pp_hard_more3.yaml.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more2/hard_ic3net_tarmac2_more2/seed_1
out: results/runs/pp_hard_more2
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_more2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_more.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
