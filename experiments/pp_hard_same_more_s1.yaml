# Predator-Prey hard, IC3Net + TarMAC 2-round with same-step rounds: the first continuation of
# seed 1 of experiments/pp_hard_same_long.yaml, as experiments/pp_hard_more*.yaml continued the
# next_step runs: 3600 updates more from its final weights and optimizer state (train.init_from)
# at the rate it ended on (1e-4, constant), the gates trained from the start. The next_step chain
# took seed 1 from 45.90 to 43.06 steps with this step (results/predator_prey.md, "Where the hard
# steps go, and 3600 updates more").
# About 1.5 s per update on one core: 1.5 hours, resumable (commit its checkpoint before stopping).
# Result (session 35): level. Training 38.29-39.25 steps per 300 updates against 38.22 at the
# start; stopped at update 2050 (checkpoint committed, resumable), where it takes 37.68 steps
# (84.7% success; 37.53 and 38.10 on evaluation seeds 11 and 12) against 38.27 at the start.
# Run from the repository root, once seed 1 of pp_hard_same_long has finished:
#   ./build/tarmac sweep --spec experiments/pp_hard_same_more_s1.yaml --threads 1
#   python3 scripts/pp_windows.py --window 600 results/runs/pp_hard_same_more_s1/hard_ic3net_tarmac2_same_more/seed_1
out: results/runs/pp_hard_same_more_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_same_more
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_same_long/hard_ic3net_tarmac2_same/seed_1/checkpoint.pt, train.updates=3600, train.gate_warmup=0, model.round_timing=same_step, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
