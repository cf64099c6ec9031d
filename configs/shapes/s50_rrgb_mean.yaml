# SHAPES 50x50, 4 agents, find[red,red,green,blue], communication: mean (paper Table 2: 82.4%).
# Train: tarmac train --config configs/shapes/s50_rrgb_mean.yaml --out runs/shapes_s50_rrgb_mean
# Episodes last 50 steps (chosen: one step per image pixel of side, as 30 for 30x30); success = all agents on their goals after the last step (docs/shapes.md).
seed: 1
env:
  name: shapes
  size: 50
  num_agents: 4
  goals: red,red,green,blue
  step_size: 2
  max_steps: 50
  empty_prob: 0.2
model:
  comm: mean
  rounds: 1
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  num_envs: 16
  updates: 15000
  lr: 0.0007
  rmsprop_alpha: 0.99
  gamma: 0.99
  normalize_advantages: true
  # Probe on s30_red_tarmac (docs/shapes.md): a constant 0.01 learnt faster than 0.05 annealed to
  # 0.01 (mean training success over updates 1050-1090: 21.6% vs 11.4%); the update count is an
  # estimate, not a measured convergence point.
  entropy_coef: 0.01
  log_interval: 50
  checkpoint_interval: 200
eval:
  episodes: 1000
