# Predator-Prey hard (10 predators, 20x20, vision 1, 80 steps), mixed mode: IC3Net + TarMAC, 2 rounds,
# the recipe that meets the paper's Table 5 number: configs/pp/hard_ic3net_tarmac2.yaml with
# same-step rounds and an entropy bonus falling from 0.01 to 0. 35.03 +- 0.57 steps over 3 seeds
# (35.95, 34.00, 35.12) against the paper's 35.57 (experiments/pp_hard_same_ent.yaml, the same
# settings as overrides; results/predator_prey.md, "An entropy bonus on hard"). About 2 hours of
# one core, or 1 hour of two threads; resumable (--resume).
# Train: tarmac train --config configs/pp/hard_ic3net_tarmac2_ent.yaml --out runs/pp_hard_ic3net_tarmac2_ent
# Settings after IC3Net's README (hidden 128, lr 0.001, --detach_gap 10) and trainer.py
# (RMSprop alpha 0.97 eps 1e-6, gamma 1, value_coeff 0.01, no clipping), but with an entropy bonus.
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
  # Round 2 hears this step's round 1 (IC3Net's comm passes), not the paper's eq. 4 timing; with
  # the bonus below it learns several times faster than either timing without it.
  round_timing: same_step
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  algo: ic3net
  mean_ratio: 0.0
  # Every gate held open and untrained for the first half of the run; without it the gates shut
  # before the messages mean anything (results/predator_prey.md, "Gate warm-up"). IC3Net has no
  # warm-up. 7200 updates (20.0-21.4M env steps) with the rate falling linearly to 1e-4 and 3600
  # of warm-up, the medium recipe; with this file's round timing and bonus: 35.95, 34.00 and 35.12
  # steps on seeds 1-3 (93.5-94.5% success; 76.8-77.0 with the messages zeroed).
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
  # Without it the action entropy fell to 0.25-0.40 nats by update 600 and seeds 2 and 3
  # collapsed (60.54 and 48.95 steps); with it none did.
  entropy_coef: 0.01
  entropy_coef_final: 0.0
  max_grad_norm: 0
  normalize_advantages: false
  bptt: 10
  log_interval: 50
  checkpoint_interval: 50
eval:
  episodes: 1000
