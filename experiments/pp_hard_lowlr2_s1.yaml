# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 1: fine-tuning at a still lower rate.
# experiments/pp_hard_lowlr_s1.yaml trained 3600 updates at a constant 3e-5 (37.50 steps). This
# run starts from its final checkpoint and trains 2400 updates more at a constant 1e-5 with the
# gates trained.
# Result (session 32): 38.27 steps (82.2% success; 75.83 zeroed, 76.12 shuffled; 37.26 and 37.98
# on evaluation seeds 11 and 12), 0.76 more than its start.
# See results/predator_prey.md, "Fine-tuning at 3e-5, then 1e-5".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root, after experiments/pp_hard_lowlr_s1.yaml:
#   ./build/tarmac sweep --spec experiments/pp_hard_lowlr2_s1.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_lowlr2_s1/hard_ic3net_tarmac2_lowlr2/seed_1
out: results/runs/pp_hard_lowlr2_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_lowlr2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s1/hard_ic3net_tarmac2_lowlr/seed_1/checkpoint.pt, train.updates=2400, train.gate_warmup=0, train.lr=0.00001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
