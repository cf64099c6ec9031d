# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 3: backpropagation through whole episodes.
# Every hard run so far cut the gradient every 10 steps (train.bptt=10, IC3Net's --detach_gap 10),
# while the predators take 23.5-24.8 steps to find the prey: a search that remembers where it has
# been can only be learnt through longer gradients. This run starts from seed 3's checkpoint after
# the 3600 updates at 3e-5 (experiments/pp_hard_lowlr_s3.yaml) and trains 2400 updates more at the
# same constant 3e-5 with train.bptt=0 (the whole episode).
# Result (session 33): stopped at update 700 of 2400 (resumable); its checkpoint there takes 41.20
# steps (79.3% success), against 38.68 at the start: no gain.
# See results/predator_prey.md, "Whole-episode BPTT".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_bptt_s3.yaml
#   python3 scripts/pp_windows.py --window 350 --gates-from 0 results/runs/pp_hard_bptt_s3/hard_ic3net_tarmac2_bptt/seed_3
out: results/runs/pp_hard_bptt_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_bptt
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s3/hard_ic3net_tarmac2_lowlr/seed_3/checkpoint.pt, train.updates=2400, train.gate_warmup=0, train.lr=0.00003, train.lr_final=-1, train.bptt=0, train.log_interval=50, train.checkpoint_interval=50]
