# Table 5, Predator-Prey easy, with the gate warm-up: the three gated methods hold every gate open
# and untrained for the first 2500 of their 5000 updates (train.gate_warmup), then learn their
# gates. Without it, under IC3Net's rule that a silent agent also hears nothing (model.gate:
# both), the gates shut before the messages mean anything (results/predator_prey.md, "The gate
# is what stops IC3Net + TarMAC from communicating"). CommNet has no gate and is the Table 5
# recipe, retrained on this machine's kernels. Same budget as experiments/pp_table5.yaml.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/pp_easy_warm.yaml
# Table:  python3 scripts/pp_table.py results/runs/pp_warm
out: results/runs/pp_warm
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_commnet
    config: configs/pp/easy_commnet.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=100]
  - name: easy_ic3net
    config: configs/pp/easy_ic3net.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500]
  - name: easy_ic3net_tarmac
    config: configs/pp/easy_ic3net_tarmac.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500]
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, model.round_timing=next_step, train.lr_final=-1]
