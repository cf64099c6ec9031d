# Figure 3, Traffic Junction hard: message value size x rounds, one seed each. Value size 32 is the
# default config, so those two points are results/runs/tj_hard/tarmac{1,2}/seed_1 of experiments/tj_hard.yaml.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/tj_fig3.yaml
out: results/runs/tj_fig3
jobs: 1
seeds: [1]
runs:
  - {name: tarmac2_v1, config: configs/tj/hard_tarmac2.yaml, overrides: [model.value_dim=1]}
  - {name: tarmac1_v1, config: configs/tj/hard_tarmac1.yaml, overrides: [model.value_dim=1]}
  - {name: tarmac2_v4, config: configs/tj/hard_tarmac2.yaml, overrides: [model.value_dim=4]}
  - {name: tarmac1_v4, config: configs/tj/hard_tarmac1.yaml, overrides: [model.value_dim=4]}
  - {name: tarmac2_v16, config: configs/tj/hard_tarmac2.yaml, overrides: [model.value_dim=16]}
  - {name: tarmac1_v16, config: configs/tj/hard_tarmac1.yaml, overrides: [model.value_dim=16]}
  - {name: tarmac2_v64, config: configs/tj/hard_tarmac2.yaml, overrides: [model.value_dim=64]}
  - {name: tarmac1_v64, config: configs/tj/hard_tarmac1.yaml, overrides: [model.value_dim=64]}
