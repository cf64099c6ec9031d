# Predator-Prey hard, IC3Net + TarMAC 2-round: experiments/pp_hard_more2.yaml on seed 2. It starts
# from the final checkpoint of experiments/pp_hard_more_s2.yaml (seed 2 after 3600 updates more,
# committed with git add -f as its starting point) and trains 7200 updates more at the same
# constant 1e-4, as pp_hard_more2 did for seed 1 (43.06 -> 42.74) and pp_hard_more2_s3 for seed 3
# (47.08 -> 40.88), so all three seeds get the same 10800 updates after the 7200-update recipe.
# About 0.4 s per update alone with --threads 2, 1 s beside a second run; resumable (commit its
# checkpoint with git add -f before stopping).
# Result (sessions 29-30): 42.62 steps (76.9% success; 74.21 with its messages zeroed, 77.45
# shuffled; 41.06 and 41.28 on evaluation seeds 11 and 12), 1.86 fewer than its start, so the
# three seeds take 42.08 +- 0.60 after 10800 updates more (results/predator_prey.md, "7200
# updates more again, for seeds 1, 2 and 3"). Its final checkpoint is committed (git add -f).
# Run from the repository root, after pp_hard_more_s2 has finished:
#   ./build/tarmac sweep --spec experiments/pp_hard_more2_s2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more2_s2/hard_ic3net_tarmac2_more2/seed_2
out: results/runs/pp_hard_more2_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_more2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_more_s2/hard_ic3net_tarmac2_more/seed_2/checkpoint.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
