# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 3: a third continuation.
# experiments/pp_hard_more2_s3.yaml took seed 3 from 47.08 to 40.88 steps in 7200 updates more at
# a constant 1e-4, its last 600-update window its lowest (42.53 training steps), so the search
# was still improving. This run starts from that run's final checkpoint, shipped as
# models/pp_hard_ic3net_tarmac2_more2_s3.pt (byte for byte the run's checkpoint.pt), and trains
# 7200 updates more at the same rate with the gates trained.
# Result (session 30): 38.56 steps (87.1% success; 74.78 with its messages zeroed, 76.95
# shuffled; 37.05 and 37.24 on evaluation seeds 11 and 12), shipped as
# models/pp_hard_ic3net_tarmac2_more3_s3.pt (results/predator_prey.md, "A third continuation").
# About 0.4 s per update alone with --threads 2, 1 s beside a second run; resumable (commit its
# checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more3_s3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more3_s3/hard_ic3net_tarmac2_more3/seed_3
out: results/runs/pp_hard_more3_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_more3
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_more2_s3.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
