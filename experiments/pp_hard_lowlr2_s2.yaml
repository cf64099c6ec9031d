# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 2: fine-tuning at a still lower rate.
# experiments/pp_hard_lowlr_s2.yaml trained 3600 updates at a constant 3e-5 (38.32 steps). This
# run starts from its final checkpoint and trains 2400 updates more at a constant 1e-5 with the
# gates trained.
# Result (session 32): 37.99 steps (83.7% success; 74.51 zeroed, 76.33 shuffled; 38.55 and 37.96
# on evaluation seeds 11 and 12), 0.32 fewer than its start.
# See results/predator_prey.md, "Fine-tuning at 3e-5, then 1e-5".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root, after experiments/pp_hard_lowlr_s2.yaml:
#   ./build/tarmac sweep --spec experiments/pp_hard_lowlr2_s2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_lowlr2_s2/hard_ic3net_tarmac2_lowlr2/seed_2
out: results/runs/pp_hard_lowlr2_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_lowlr2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s2/hard_ic3net_tarmac2_lowlr/seed_2/checkpoint.pt, train.updates=2400, train.gate_warmup=0, train.lr=0.00001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
