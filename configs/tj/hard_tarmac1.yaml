# Traffic Junction hard, communication: tarmac1 (paper Table 3).
# Train: tarmac train --config configs/tj/hard_tarmac1.yaml --out runs/tj_hard_tarmac1
seed: 1
env:
  name: traffic_junction
  difficulty: hard
model:
  comm: tarmac
  rounds: 1
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  num_envs: 16
  updates: 20000
  lr: 0.0007
  rmsprop_alpha: 0.99
  gamma: 0.99
  entropy_coef: 0.01
  log_interval: 50
  checkpoint_interval: 200
eval:
  episodes: 1000
