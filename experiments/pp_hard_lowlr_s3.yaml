# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 3: fine-tuning at a lower rate.
# At a constant 1e-4, seed 3 stopped gaining after about 80M environment steps
# (experiments/pp_hard_more4_s3.yaml). This run starts from seed 3's checkpoint after 18000
# updates more (38.56 steps) and trains 3600 updates more at a constant 3e-5 with the gates trained.
# Result (session 32): 38.68 steps (86.2% success; 74.99 zeroed, 77.21 shuffled; 36.92 and 37.12
# on evaluation seeds 11 and 12), 0.12 more than its start: no gain.
# See results/predator_prey.md, "Fine-tuning at 3e-5, then 1e-5".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_lowlr_s3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_lowlr_s3/hard_ic3net_tarmac2_lowlr/seed_3
out: results/runs/pp_hard_lowlr_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_lowlr
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_more3_s3.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.00003, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
