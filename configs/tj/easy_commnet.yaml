# Traffic Junction easy, communication: commnet (paper Table 3).
# Train: tarmac train --config configs/tj/easy_commnet.yaml --out runs/tj_easy_commnet
seed: 1
env:
  name: traffic_junction
  difficulty: easy
  # Arrival-rate curriculum (IC3Net's easy setting): 0.1 rising to the preset's 0.3 over the first
  # 1500 updates. Without it, TarMAC seeds 1 and 3 settled at 95.9% (crossing platoons collide at
  # the junction); with it seed 1 reached 98.5%.
  p_arrive_min: 0.1
  curr_start: 0
  curr_end: 1500
model:
  comm: commnet
  rounds: 1
  hidden: 128
  key_dim: 16
  value_dim: 32
train:
  num_envs: 16
  updates: 3000
  lr: 0.0007
  rmsprop_alpha: 0.99
  gamma: 0.99
  # The paper's constant 0.01 collapses the policy to always-gas within ~50 updates here (measured:
  # success stays at the all-gas 28% on easy); a high bonus annealed to 0.01 keeps exploring until
  # the agents have learnt when to brake. Advantages are normalised per batch, so the bonus is
  # relative to unit-variance advantages.
  normalize_advantages: true
  entropy_coef: 0.3
  entropy_coef_final: 0.01
  log_interval: 50
  checkpoint_interval: 200
eval:
  episodes: 1000
