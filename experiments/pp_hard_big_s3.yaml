# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 3: 256 episodes per update, the `big` run of
# experiments/pp_hard_big_s1.yaml (individual returns) for seed 3, for the 620 updates at which
# seed 1's run was stopped. It starts from seed 3's checkpoint after the 3600 updates at 3e-5
# (experiments/pp_hard_lowlr_s3.yaml) and trains at a constant 5e-5.
# Result (session 33): 35.99 steps (95.3% success; 33.94 and 35.02 on evaluation seeds 11 and 12), against
# 38.68 at the start; shipped as models/pp_hard_ic3net_tarmac2_big_s3.pt.
# See results/predator_prey.md, "256 episodes per update".
# Resumable (commit the checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_big_s3.yaml
#   python3 scripts/pp_windows.py --window 220 --gates-from 0 results/runs/pp_hard_big_s3/hard_ic3net_tarmac2_big/seed_3
out: results/runs/pp_hard_big_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_big
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s3/hard_ic3net_tarmac2_lowlr/seed_3/checkpoint.pt, train.num_envs=256, train.updates=620, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
