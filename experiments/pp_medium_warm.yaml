# Table 5, Predator-Prey medium, with the gate warm-up (as experiments/pp_easy_warm.yaml for easy):
# the three gated methods hold every gate open and untrained for the first 750 of their 1500
# updates (the train.gate_warmup of configs/pp/medium_ic3net*.yaml), then learn their gates.
# CommNet has no gate and is the Table 5 recipe, retrained on this machine's kernels. Same budget
# as experiments/pp_table5.yaml (about 15 min of one core per run).
# Run from the repository root:  ./build/tarmac sweep --spec experiments/pp_medium_warm.yaml
# Table:  python3 scripts/pp_table.py results/runs/pp_warm
out: results/runs/pp_warm
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: medium_commnet
    config: configs/pp/medium_commnet.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50]
  - name: medium_ic3net
    config: configs/pp/medium_ic3net.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750]
  - name: medium_ic3net_tarmac
    config: configs/pp/medium_ic3net_tarmac.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750]
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750, model.round_timing=next_step, train.lr_final=-1]
