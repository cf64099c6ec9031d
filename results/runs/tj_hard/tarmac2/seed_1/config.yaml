seed: 1
env:
  name: traffic_junction
  difficulty: hard
  max_agents: 0
  p_arrive: -1
  vision: -1
  max_steps: 0
  p_arrive_min: 0.02
  curr_start: 250
  curr_end: 2000
model:
  comm: tarmac
  hidden: 128
  key_dim: 16
  value_dim: 32
  rounds: 2
  critic_hidden: 128
train:
  num_envs: 16
  updates: 4000
  lr: 0.0007
  rmsprop_alpha: 0.99
  rmsprop_eps: 1e-05
  gamma: 0.99
  entropy_coef: 0.05
  entropy_coef_final: 0.01
  value_coef: 0.5
  critic_detach: true
  normalize_advantages: true
  max_grad_norm: 0.5
  bptt: 0
  shards: 2
  threads: 2
  log_interval: 50
  checkpoint_interval: 50
eval:
  episodes: 1000
  seed: 1000003
  num_envs: 100
  greedy: false
