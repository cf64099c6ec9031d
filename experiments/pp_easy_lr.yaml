# Table 5, Predator-Prey easy: the learning-rate decay that took IC3Net + TarMAC 2-round from
# 11.51 +- 2.25 to 8.95 +- 0.03 steps (experiments/pp_easy_tune.yaml) applied to the other three
# methods. Each run is its row of experiments/pp_easy_warm.yaml (5000 updates; the gated methods
# hold their gates open for the first 2500) with the rate falling linearly from 1e-3 to 1e-4, so
# the seeds compare one to one with results/runs/pp_warm. The 2-round row with the same decay is
# easy_lr_decay of experiments/pp_easy_tune.yaml (results/runs/pp_tune). Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_lr.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_lr
out: results/runs/pp_easy_lr
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_commnet
    config: configs/pp/easy_commnet.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.lr_final=0.0001]
  - name: easy_ic3net
    config: configs/pp/easy_ic3net.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, train.lr_final=0.0001]
  - name: easy_ic3net_tarmac
    config: configs/pp/easy_ic3net_tarmac.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, train.lr_final=0.0001]
