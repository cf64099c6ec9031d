# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 1: fine-tuning at a lower rate.
# At a constant 1e-4, seed 3 stopped gaining after about 80M environment steps
# (experiments/pp_hard_more4_s3.yaml). This run starts from seed 1's checkpoint after 18000
# updates more (40.51 steps) and trains 3600 updates more at a constant 3e-5 with the gates trained.
# Result (session 32): 37.50 steps (86.9% success; 75.73 zeroed, 76.22 shuffled; 36.17 and 37.51
# on evaluation seeds 11 and 12), 3.01 fewer than its start; shipped as
# models/pp_hard_ic3net_tarmac2_lowlr_s1.pt.
# See results/predator_prey.md, "Fine-tuning at 3e-5, then 1e-5".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_lowlr_s1.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_lowlr_s1/hard_ic3net_tarmac2_lowlr/seed_1
out: results/runs/pp_hard_lowlr_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_lowlr
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_more3/hard_ic3net_tarmac2_more3/seed_1/checkpoint.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.00003, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
