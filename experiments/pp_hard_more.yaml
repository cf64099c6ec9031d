# Predator-Prey hard, IC3Net + TarMAC 2-round: does more training move the model of
# experiments/pp_hard_long_warm.yaml (seed 1, 45.90 steps after 7200 updates, 27.3M
# environment steps, still falling by 0.5-3.6 steps per 600 updates at the end) towards the
# paper's 35.57? A new run starts from its final weights and optimizer state
# (models/pp_hard_ic3net_tarmac2_u7200.pt, train.init_from) and trains 3600 updates more (about 10M
# environment steps) at the rate it ended on (1e-4, constant), its gates trained from the start.
# A second run does the same with shared returns (train.mean_ratio=1, each agent trained on the
# mean of all agents' returns): the model's predators find the prey no sooner than a search
# without messages does (28.88 of its 45.90 steps; results/predator_prey.md, "Where the hard
# steps go"), and on easy shared returns spread the predators' search.
# 1-2 s per update on one core: 1.5-2 hours, resumable (commit its checkpoint before stopping).
# Result (session 24): 43.06 steps (78.3% success; 74.95 with its messages zeroed), the find
# phase 25.89 steps against 28.88; shared returns 51.54, coming apart after 2400 updates
# (results/predator_prey.md, "Where the hard steps go, and 3600 updates more").
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more.yaml
#   python3 scripts/pp_windows.py --window 600 results/runs/pp_hard_more/hard_ic3net_tarmac2_more/seed_1
out: results/runs/pp_hard_more
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_more
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_u7200.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
  - name: hard_ic3net_tarmac2_more_shared
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_u7200.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50, train.mean_ratio=1]
