# Table 2, SHAPES: 3 settings x {none, mean, tarmac} x 5 seeds, at a budget this machine allows.
# Overrides: 64 environments per update with lr 0.0014 (docs/shapes.md: twice the throughput per
# core of 16 environments, at about the same learning per frame), 3000 updates = 5.76M frames on
# 30x30 and 9.6M on 50x50 (the configs' 10000 / 15000 updates of 16 environments are about the
# same frame counts). The paper's runs used far more (the original code's default is 1e9 frames).
# Run from the repository root:  ./build/tarmac sweep --spec experiments/shapes_table2.yaml
# Report:  ./build/tarmac report results/runs/shapes/*/seed_* --out results/shapes \
#              --paper-file experiments/paper_shapes.yaml
out: results/runs/shapes
jobs: 2
order: seeds
seeds: [1, 2, 3, 4, 5]
runs:
  - name: s30_red_none
    config: configs/shapes/s30_red_none.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s30_red_mean
    config: configs/shapes/s30_red_mean.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s30_red_tarmac
    config: configs/shapes/s30_red_tarmac.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_red_none
    config: configs/shapes/s50_red_none.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_red_mean
    config: configs/shapes/s50_red_mean.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_red_tarmac
    config: configs/shapes/s50_red_tarmac.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_rrgb_none
    config: configs/shapes/s50_rrgb_none.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_rrgb_mean
    config: configs/shapes/s50_rrgb_mean.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
  - name: s50_rrgb_tarmac
    config: configs/shapes/s50_rrgb_tarmac.yaml
    overrides: [train.num_envs=64, train.lr=0.0014, train.updates=3000, train.checkpoint_interval=100]
