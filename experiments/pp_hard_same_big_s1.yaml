# Predator-Prey hard, IC3Net + TarMAC 2-round with same-step rounds, seed 1: the lever that gave
# the next_step chain its last gains (256 episodes per update at a constant 5e-5,
# experiments/pp_hard_big_s1.yaml), applied directly to seed 1 of experiments/pp_hard_same_long.yaml
# after its 7200 updates (38.27 steps). 3600 updates more at 1e-4 (experiments/
# pp_hard_same_more_s1.yaml) had left it level (training 38.29-39.25 per 300 updates, stopped
# at update 2050).
# Result (session 35): stopped at update 680 (checkpoint committed, resumable): 37.74 steps (88.1%
# success; 37.14 and 38.25 on evaluation seeds 11 and 12) against 38.27 at the start; training
# 38.18 → 37.64 steps per 100 updates.
# About 3 s per update on one core; stop it when its training windows level off (resumable;
# commit its checkpoint before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_same_big_s1.yaml --threads 1
#   python3 scripts/pp_windows.py --window 100 results/runs/pp_hard_same_big_s1/hard_ic3net_tarmac2_same_big/seed_1
out: results/runs/pp_hard_same_big_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_same_big
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_same_long/hard_ic3net_tarmac2_same/seed_1/checkpoint.pt, train.num_envs=256, train.updates=2000, train.gate_warmup=0, model.round_timing=same_step, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
