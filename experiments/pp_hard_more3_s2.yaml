# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 2: a third continuation, as
# experiments/pp_hard_more3_s3.yaml for seed 3. experiments/pp_hard_more2_s2.yaml took seed 2 from
# 44.47 to 42.62 steps in 7200 updates more at a constant 1e-4, its last 600-update window its
# lowest (40.66 training steps). This run starts from that run's final checkpoint (committed with
# git add -f as its starting point) and trains 7200 updates more at the same rate with the gates
# trained.
# Result (session 30): 40.01 steps (82.5% success; 74.61 with its messages zeroed, 76.95
# shuffled; 39.51 and 39.22 on evaluation seeds 11 and 12), 2.61 fewer than its start
# (results/predator_prey.md, "A third continuation"). Its final checkpoint is committed.
# About 0.4 s per update alone with --threads 2, 0.7-1 s beside a second run; resumable (commit
# its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more3_s2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more3_s2/hard_ic3net_tarmac2_more3/seed_2
out: results/runs/pp_hard_more3_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_more3
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_more2_s2/hard_ic3net_tarmac2_more2/seed_2/checkpoint.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
