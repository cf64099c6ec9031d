# Predator-Prey hard, IC3Net + TarMAC 2-round: experiments/pp_hard_more_s3.yaml on seed 2, so all
# three seeds get the same continuation. It starts from the final checkpoint of
# experiments/pp_hard_long_warm_s2.yaml (seed 2 of pp_hard_long_warm again, 45.58 steps) and trains
# 3600 updates more at a constant 1e-4 with the gates trained throughout; then
# experiments/pp_hard_more2.yaml's 7200 updates more follow from its final checkpoint, as for
# seeds 1 (45.90 -> 43.06 -> 42.74) and 3 (51.47 -> 47.08 -> 40.88).
# About 0.4 s per update alone with --threads 2, 1 s beside a second run; resumable (commit its
# checkpoint with git add -f before stopping).
# Result (session 29): 44.47 steps (73.5% success; 73.95 zeroed, 76.77 shuffled), from 45.58;
# 1416 s alone with --threads 2. Its checkpoint is committed (git add -f) for pp_hard_more2_s2.
# Run from the repository root, after pp_hard_long_warm_s2 has finished:
#   ./build/tarmac sweep --spec experiments/pp_hard_more_s2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more_s2/hard_ic3net_tarmac2_more/seed_2
out: results/runs/pp_hard_more_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_more
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_long_warm_s2/hard_ic3net_tarmac2/seed_2/checkpoint.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
