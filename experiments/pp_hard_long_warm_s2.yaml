# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 2 of experiments/pp_hard_long_warm.yaml again,
# into its own directory: that run's final checkpoint (45.58 steps, session 23) was not committed,
# and it is the starting point of the continuation of seed 2 (experiments/pp_hard_more_s2.yaml),
# as the committed checkpoints of seeds 1 and 3 were of theirs. Training is deterministic, so this
# run must end with the same final evaluation as results/runs/pp_hard_long_warm/hard_ic3net_tarmac2/seed_2;
# diff the two final_eval.json files to check it. About 1.1 s per update on one thread beside a
# second run (2.2 h); the original run logged 14215 s over sessions 21-23. Resumable (commit its
# checkpoint with git add -f before stopping).
# Result (session 29, a fresh machine, resumed once at update 2050 with --threads 2 after 1): its
# final_eval.json is byte for byte the original's (45.583 steps) and every metrics.csv row matches
# but the wall-clock columns; its checkpoint is committed (git add -f) for pp_hard_more_s2.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_long_warm_s2.yaml
#   diff results/runs/pp_hard_long_warm/hard_ic3net_tarmac2/seed_2/final_eval.json \
#        results/runs/pp_hard_long_warm_s2/hard_ic3net_tarmac2/seed_2/final_eval.json
out: results/runs/pp_hard_long_warm_s2
jobs: 1
order: seeds
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, model.round_timing=next_step, train.lr_final=0.0001]
