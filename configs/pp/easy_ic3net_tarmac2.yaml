# Predator-Prey easy (3 predators, 5x5, vision 0, 20 steps), mixed mode: IC3Net + TarMAC, 2 rounds.
# Paper Table 5 (average steps to finish an episode, lower is better); docs/predator_prey.md.
# Train: tarmac train --config configs/pp/easy_ic3net_tarmac2.yaml --out runs/pp_easy_ic3net_tarmac2
# Settings after IC3Net's README (hidden 128, lr 0.001, --detach_gap 10) and trainer.py
# (RMSprop alpha 0.97 eps 1e-6, gamma 1, value_coeff 0.01, no entropy bonus, no clipping).
# IC3Net's update sees ~8000 env steps (16 processes x 500); ours sees num_envs episodes, and
# the number of updates is a compute choice (easy: 0.16 s per update on one thread, measured).
seed: 1
env:
  name: predator_prey
  difficulty: easy
  mode: mixed
  # IC3Net's mixed mode pays 0 per step on the prey (PREY_REWARD in its predator_prey_env.py); the
  # paper's text says +0.05 (the env default). Easy ic3net_tarmac, 2500 updates: 14.66 steps with
  # 0, 17.14 with 0.05 (docs/predator_prey.md).
  on_prey_reward: 0.0
  prey_comm: false
model:
  comm: ic3net_tarmac
  rounds: 2
  # Round 2 hears this step's observations, as IC3Net's comm passes (docs/predator_prey.md, "When
  # the rounds are heard"): 9.17 and 9.35 steps on seeds 1-2 against 10.67-13.55 with next_step (the
  # paper's eq. 4, used by the runs before 2026-12-18); seed 3 collapsed (results/predator_prey.md).
  round_timing: same_step
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  algo: ic3net
  mean_ratio: 0.0
  # Every gate held open and untrained for the first 2500 updates (half of the budget); without
  # it the gates shut before the messages mean anything (results/predator_prey.md, "Gate
  # warm-up"). IC3Net has no warm-up.
  gate_warmup: 2500
  num_envs: 64
  shards: 2
  # 5000 updates (3.5M env steps) with the learning rate falling linearly to 1e-4: 8.98, 8.95 and
  # 8.90 steps on seeds 1-3, against 9.17, 9.35 and 16.02 at a constant 1e-3, whose seed 3
  # collapsed (experiments/pp_easy_tune.yaml, results/predator_prey.md "Learning-rate decay").
  # Runs before 2026-12-18 used 20000 updates at a constant rate (train.lr_final=-1).
  updates: 5000
  lr: 0.001
  lr_final: 0.0001
  rmsprop_alpha: 0.97
  rmsprop_eps: 1.0e-06
  gamma: 1.0
  value_coef: 0.01
  entropy_coef: 0.0
  max_grad_norm: 0
  normalize_advantages: false
  bptt: 10
  log_interval: 50
  checkpoint_interval: 200
eval:
  episodes: 1000
