# Predator-Prey hard (10 predators, 20x20, vision 1, 80 steps), mixed mode: IC3Net + TarMAC, 2 rounds.
# Paper Table 5 (average steps to finish an episode, lower is better); docs/predator_prey.md.
# Train: tarmac train --config configs/pp/hard_ic3net_tarmac2.yaml --out runs/pp_hard_ic3net_tarmac2
# Settings after IC3Net's README (hidden 128, lr 0.001, --detach_gap 10) and trainer.py
# (RMSprop alpha 0.97 eps 1e-6, gamma 1, value_coeff 0.01, no entropy bonus, no clipping).
# IC3Net's update sees ~8000 env steps (16 processes x 500); ours sees num_envs episodes, and
# the number of updates is a compute choice.
seed: 1
env:
  name: predator_prey
  difficulty: hard
  mode: mixed
  # IC3Net's mixed mode pays 0 per step on the prey (PREY_REWARD in its predator_prey_env.py); the
  # paper's text says +0.05 (the env default). Easy ic3net_tarmac, 2500 updates: 14.66 steps with
  # 0, 17.14 with 0.05 (docs/predator_prey.md).
  on_prey_reward: 0.0
  prey_comm: false
model:
  comm: ic3net_tarmac
  rounds: 2
  # The paper's eq. 4: both rounds read at the next step. same_step (IC3Net's comm passes) measured
  # worse on medium: 27.42 +- 0.76 against 24.14 +- 1.83 steps over 3 seeds at 1500 updates; on
  # hard seed 1 76.18 against 75.23 (results/predator_prey.md, "Same-step rounds").
  round_timing: next_step
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  algo: ic3net
  mean_ratio: 0.0
  # Every gate held open and untrained for the first half of the run; without it the gates shut
  # before the messages mean anything (results/predator_prey.md, "Gate warm-up"). IC3Net has no
  # warm-up. 7200 updates (27.3M env steps on seed 1) with the rate falling linearly to 1e-4 and 3600 of
  # warm-up, the medium recipe: 45.90 steps on seed 1 (72.2% success; 75.28 with its messages
  # zeroed), against 72.29-75.23 over 3 seeds with 1800 updates, a warm-up of 900 and a constant
  # rate (experiments/pp_hard_long_warm.yaml, results/predator_prey.md "Hard with the gates held
  # open for half of 7200 updates"). Runs before 2026-12-18 used 10000 updates, a warm-up of 900
  # and a constant rate (train.lr_final=-1).
  gate_warmup: 3600
  num_envs: 64
  shards: 2
  updates: 7200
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
