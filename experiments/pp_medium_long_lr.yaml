# Predator-Prey medium, IC3Net + TarMAC 2-round for 6000 updates as in
# experiments/pp_medium_long.yaml, with the learning rate falling linearly from 1e-3 to 1e-4 over
# the run. At the constant rate, seed 1 reached 17.69 training steps at update 3000 and then lost
# it: its gates fell from about 90% to 50-60% open and it ended near 27 steps, the level of a
# search without messages. This asks whether a shrinking rate keeps what was learnt.
# Result: seed 1 15.54 steps, 98.5% success, 31.54 with messages zeroed (session 18); seeds 2 and 3
# 27.70 and 27.09, their gates mostly shut and their messages unused (session 19): 23.44 +- 3.96.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_medium_long_lr.yaml
#   python3 scripts/pp_table.py results/runs/pp_medium_long_lr
out: results/runs/pp_medium_long_lr
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=6000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750, model.round_timing=next_step, train.lr_final=0.0001]
