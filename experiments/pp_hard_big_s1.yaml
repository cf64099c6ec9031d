# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 1: 256 episodes per update, with and without
# fully shared returns. The predators flock while they search (results/predator_prey.md,
# "Where the hard searches go"), which individual returns reward; half-shared returns at 64
# episodes per update did not help (experiments/pp_hard_coop_s1.yaml), and fully shared ones at
# 64 episodes and 1e-4 came apart (session 24), each predator's part of the mean return drowning in
# the others'. Four times the batch cuts that noise. Both runs start from seed 1's checkpoint
# after the 3600 updates at 3e-5 (experiments/pp_hard_lowlr_s1.yaml) and train at a constant 5e-5:
# `big` keeps individual returns (the control), `big_shared` sets train.mean_ratio=1.
# Result (session 33): both stopped to free their cores for seeds 2 and 3 (resumable). `big` at
# update 620: 36.34 steps (89.4% success; 35.28 and 36.36 on evaluation seeds 11 and 12), against
# 37.50 at the start, its training level; `big_shared` at update 660: 37.24 (36.04, 36.24): shared
# returns do not come apart at this batch, and do not help.
# See results/predator_prey.md, "256 episodes per update".
# Resumable (commit the checkpoints with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_big_s1.yaml
#   python3 scripts/pp_windows.py --window 220 --gates-from 0 results/runs/pp_hard_big_s1/*/seed_1
out: results/runs/pp_hard_big_s1
jobs: 2
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_big
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s1/hard_ic3net_tarmac2_lowlr/seed_1/checkpoint.pt, train.num_envs=256, train.updates=2000, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
  - name: hard_ic3net_tarmac2_big_shared
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s1/hard_ic3net_tarmac2_lowlr/seed_1/checkpoint.pt, train.num_envs=256, train.updates=2000, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.mean_ratio=1, train.log_interval=20, train.checkpoint_interval=20]
