# Predator-Prey hard, IC3Net + TarMAC 2-round: experiments/pp_hard_more2.yaml on seed 3.
# experiments/pp_hard_more_s3.yaml took seed 3 from 51.47 to 47.08 steps in 3600 updates more at a
# constant 1e-4, its last two 600-update windows its lowest (46.14, 46.04 training steps). This
# run starts from that run's final checkpoint (committed with git add -f as its starting point)
# and trains 7200 updates more at the same rate, as pp_hard_more2 did for seed 1 (43.06 -> 42.74).
# Result (sessions 28-29): 40.88 steps (92.7% success; 39.74 and 40.09 on evaluation seeds 11 and
# 12), shipped as models/pp_hard_ic3net_tarmac2_more2_s3.pt (results/predator_prey.md, "7200
# updates more again, for seeds 1, 2 and 3").
# About 0.4 s per update alone with --threads 2 (4450 updates in 31 min, session 28), 1 s beside
# a second run; resumable (commit its
# checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more2_s3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more2_s3/hard_ic3net_tarmac2_more2/seed_3
out: results/runs/pp_hard_more2_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_more2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_more_s3/hard_ic3net_tarmac2_more/seed_3/checkpoint.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
