seed: 4
env:
  name: traffic_junction
  difficulty: easy
  max_agents: 0
  p_arrive: -1
  vision: -1
  max_steps: 0
  p_arrive_min: 0.1
  curr_start: 0
  curr_end: 1500
model:
  comm: tarmac
  hidden: 128
  key_dim: 16
  value_dim: 32
  rounds: 1
  critic_hidden: 128
train:
  num_envs: 16
  updates: 3000
  lr: 0.0007
  rmsprop_alpha: 0.99
  rmsprop_eps: 1e-05
  gamma: 0.99
  entropy_coef: 0.3
  entropy_coef_final: 0.01
  value_coef: 0.5
  critic_detach: true
  normalize_advantages: true
  max_grad_norm: 0.5
  bptt: 0
  shards: 2
  threads: 1
  log_interval: 50
  checkpoint_interval: 200
eval:
  episodes: 1000
  seed: 1000003
  num_envs: 100
  greedy: false
