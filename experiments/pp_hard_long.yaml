# Figure 5 (hard), longer: IC3Net against IC3Net + TarMAC 2-round on Predator-Prey hard at 4x
# the Table 5 budget (1800 updates of 64 episodes, about 9M environment steps, against 450 in
# experiments/pp_table5.yaml). The paper's claim to check: the 2-round model converges faster
# than IC3Net and ends lower (35.57 against 52.4 steps). The first 450 updates of each run repeat
# the Table 5 run of the same seed (same recipe, constant learning rate).
# Run from the repository root:  ./build/tarmac sweep --spec experiments/pp_hard_long.yaml
# Curves:  ./build/tarmac report results/runs/pp_hard_long/*/seed_* --out results/pp_hard_long \
#              --metric steps_taken --curve-metric env_steps_taken --paper-file experiments/paper_pp.yaml
out: results/runs/pp_hard_long
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net
    config: configs/pp/hard_ic3net.yaml
    overrides: [train.updates=1800, train.log_interval=50, train.checkpoint_interval=50]
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=1800, train.log_interval=50, train.checkpoint_interval=50]
