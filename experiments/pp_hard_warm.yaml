# Figure 5 (hard), longer: IC3Net against IC3Net + TarMAC 2-round on Predator-Prey hard at 4x
# the Table 5 budget (1800 updates of 64 episodes, about 9M environment steps, against 450 in
# experiments/pp_table5.yaml). The paper's claim to check: the 2-round model converges faster
# than IC3Net and ends lower (35.57 against 52.4 steps). Both hold their gates open and untrained
# for the first 900 updates (train.gate_warmup, as in experiments/pp_easy_warm.yaml): under
# IC3Net's gate rule the gates otherwise shut before the messages mean anything.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/pp_hard_warm.yaml
# Curves:  ./build/tarmac report results/runs/pp_hard_warm/*/seed_* --out results/pp_hard_warm \
#              --metric steps_taken --curve-metric env_steps_taken --paper-file experiments/paper_pp.yaml
out: results/runs/pp_hard_warm
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net
    config: configs/pp/hard_ic3net.yaml
    overrides: [train.updates=1800, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=900]
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=1800, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=900, model.round_timing=next_step, train.lr_final=-1]
