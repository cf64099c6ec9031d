# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 1: a third continuation, as
# experiments/pp_hard_more3_s2.yaml and experiments/pp_hard_more3_s3.yaml for seeds 2 and 3, for a
# three-seed figure after 18000 updates more. experiments/pp_hard_more2.yaml took seed 1 from
# 43.06 to 42.74 steps in 7200 updates more at a constant 1e-4. Its checkpoint was not committed
# in session 28; session 31 retrained it (same spec, same seed) and got the same metrics.csv
# row for row (wall-clock columns aside) and the same final evaluation, and committed that
# checkpoint (git add -f) as this run's starting point. This run trains 7200 updates more at the
# same rate with the gates trained.
# Result (session 31): 40.51 steps (77.8% success; 75.75 with its messages zeroed, 76.88
# shuffled; 38.57 and 39.88 on evaluation seeds 11 and 12), 2.23 fewer than its start; with
# seeds 2 and 3 of the same continuation, 39.69 ± 0.58 over 3 seeds (results/predator_prey.md,
# "A third continuation"). Its final checkpoint is committed. 2974 s with --threads 2.
# About 0.4 s per update alone with --threads 2, 0.7-1 s beside a second run; resumable (commit
# its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more3/hard_ic3net_tarmac2_more3/seed_1
out: results/runs/pp_hard_more3
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_more3
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_more2/hard_ic3net_tarmac2_more2/seed_1/checkpoint.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
