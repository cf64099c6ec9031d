# Traffic Junction hard, communication: tarmac1 (paper Table 3).
# Train: tarmac train --config configs/tj/hard_tarmac1.yaml --out runs/tj_hard_tarmac1
seed: 1
env:
  name: traffic_junction
  difficulty: hard
  # Arrival-rate curriculum (as in IC3Net): 0.02 at first, rising in steps of 0.01 to the preset's
  # 0.05 between updates 250 and 2000. Without it the first 1500 updates stay near 1% success.
  p_arrive_min: 0.02
  curr_start: 250
  curr_end: 2000
model:
  comm: tarmac
  rounds: 1
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  num_envs: 16
  updates: 4000
  lr: 0.0007
  rmsprop_alpha: 0.99
  gamma: 0.99
  # The paper's constant 0.01 collapses the policy to a deterministic one within ~250 updates on
  # hard (measured: entropy 0.004 at 65% training success under the curriculum); 0.3 (the easy
  # setting) kept it near random (entropy 0.65 of 0.69) for the 1550 updates measured; 0.05
  # annealed to 0.01 learns steadily.
  # Advantages are normalised per batch, so the bonus is relative to unit-variance advantages.
  normalize_advantages: true
  entropy_coef: 0.05
  entropy_coef_final: 0.01
  log_interval: 50
  checkpoint_interval: 50
eval:
  episodes: 1000
