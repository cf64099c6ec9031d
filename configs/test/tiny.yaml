# Tiny config for tests: a few updates of TarMAC 2 rounds on Traffic Junction easy.
seed: 7
env:
  name: traffic_junction
  difficulty: easy
model:
  comm: tarmac
  rounds: 2
  hidden: 16
  key_dim: 4
  value_dim: 8
  critic_hidden: 16
train:
  num_envs: 4
  updates: 6
  log_interval: 2
  checkpoint_interval: 2
eval:
  episodes: 20
  num_envs: 10
