# Predator-Prey hard, CommNet with the recipe of experiments/pp_hard_same_ent.yaml and
# experiments/pp_hard_ent_others.yaml: 7200 updates, the rate falling from 1e-3 to 1e-4, and an
# entropy bonus of 0.01 falling linearly to 0 over the run (CommNet has no gates, so no warm-up;
# IC3Net's CommNet trains on shared returns, train.mean_ratio=1 in configs/pp/hard_commnet.yaml).
# With it the other three methods take 35.03 +- 0.57 (2-round), 36.65 +- 0.62 (1-round) and
# 38.36 +- 0.82 (IC3Net) steps over 3 seeds; CommNet without the bonus takes 78.97 +- 0.41
# (experiments/pp_hard_long_warm_others.yaml; paper 76.5). This spec completes the hard column of
# Table 5 with one recipe for every method.
# About 1.7 hours of one core per run (0.86 s per update without the bonus): resumable, commit its
# checkpoints before stopping. Status (session 40): seed 1 stopped with SIGINT at update 2500,
# seed 2 at 2300, still at 80 training steps (0% success; without the bonus CommNet also stays
# near 80 this early); checkpoints committed, the sweep resumes them.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_commnet_ent.yaml --threads 1
#   python3 scripts/pp_windows.py --window 600 results/runs/pp_hard_commnet_ent/*/seed_*
out: results/runs/pp_hard_commnet_ent
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_commnet_ent
    config: configs/pp/hard_commnet.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.lr_final=0.0001, train.entropy_coef=0.01, train.entropy_coef_final=0]
