# Predator-Prey easy, IC3Net + TarMAC 2-round: does a larger batch per update lower the plateau?
# The recipe of configs/pp/easy_ic3net_tarmac2.yaml (same-step rounds, the learning rate falling
# linearly from 1e-3 to 1e-4, gates held open for the first half) with 512 episodes per update
# instead of 64, for 3000 updates (about 8x the environment steps of one 64-episode update each).
# IC3Net's published commands average each update over about 8000 environment steps (16 processes
# x 500), about 900 easy episodes; ours see 64 (about 600 steps). At 64 episodes the model
# plateaus at 8.6-8.8 steps (experiments/pp_easy_long.yaml); the paper reports 7.24.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_big_batch.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_big_batch
out: results/runs/pp_easy_big_batch
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.num_envs=512, train.updates=3000, train.gate_warmup=1500, train.log_interval=25, train.checkpoint_interval=25]
