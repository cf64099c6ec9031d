# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 2: 256 episodes per update, the `big` run of
# experiments/pp_hard_big_s1.yaml (individual returns) for seed 2, for the 620 updates at which
# seed 1's run was stopped. It starts from seed 2's checkpoint after the 3600 updates at 3e-5
# (experiments/pp_hard_lowlr_s2.yaml) and trains at a constant 5e-5.
# Result (session 33): 39.60 steps (80.2% success; 38.79 and 39.20 on evaluation seeds 11 and 12), against
# 38.32 at the start.
# See results/predator_prey.md, "256 episodes per update".
# Resumable (commit the checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_big_s2.yaml
#   python3 scripts/pp_windows.py --window 220 --gates-from 0 results/runs/pp_hard_big_s2/hard_ic3net_tarmac2_big/seed_2
out: results/runs/pp_hard_big_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_big
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s2/hard_ic3net_tarmac2_lowlr/seed_2/checkpoint.pt, train.num_envs=256, train.updates=620, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
