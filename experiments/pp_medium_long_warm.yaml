# Predator-Prey medium, IC3Net + TarMAC 2-round: experiments/pp_medium_long_lr.yaml (6000 updates,
# rate falling linearly from 1e-3 to 1e-4) with the gates held open and untrained for the first
# 3000 updates instead of 750: half the run, the share the easy and hard warm-up specs use. With
# the 750-update warm-up, seed 1 reached 15.54 steps with 95% of its gates open, while seeds 2
# and 3 had shut most of their gates by update 3300 (25-34% open) and ended at 27.70 and 27.09
# steps, unchanged with their messages zeroed. This asks whether those seeds learn to use their
# messages when the gates stay open longer.
# Result (session 19): 15.95, 19.30 and 19.63 steps (18.30 +- 1.18), every seed using its messages
# (9.0-15.2 steps more with them zeroed); now the recipe of configs/pp/medium_ic3net_tarmac2.yaml.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_medium_long_warm.yaml
#   python3 scripts/pp_table.py results/runs/pp_medium_long_warm
out: results/runs/pp_medium_long_warm
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3000, model.round_timing=next_step, train.lr_final=0.0001]
