seed: 1
env:
  name: shapes
  size: 50
  cells: 0
  num_agents: 4
  goals: red,red,green,blue
  step_size: 2
  max_steps: 50
  empty_prob: 0.2
  goal_region: shape
model:
  comm: tarmac
  hidden: 128
  key_dim: 16
  value_dim: 32
  rounds: 1
  critic_hidden: 128
  encoder: linear
  image: ""
  conv_layers: 16:3:1
train:
  algo: a2c
  mean_ratio: 0
  num_envs: 64
  updates: 3000
  lr: 0.0014
  lr_final: -1
  rmsprop_alpha: 0.99
  rmsprop_eps: 1e-05
  gamma: 0.99
  entropy_coef: 0.01
  entropy_coef_final: -1
  value_coef: 0.5
  critic_detach: true
  gae_lambda: 1
  normalize_advantages: true
  max_grad_norm: 0.5
  bptt: 0
  shards: 2
  threads: 1
  log_interval: 50
  checkpoint_interval: 100
eval:
  episodes: 1000
  seed: 1000003
  num_envs: 100
  greedy: false
