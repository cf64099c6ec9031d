# Predator-Prey easy, IC3Net + TarMAC 2-round: experiments/pp_easy_long.yaml (10000 updates, the
# rate falling from 1e-3 to 1e-4, gates open for the first 2500; 8.77 +- 0.12 steps over 3 seeds)
# with one change, an entropy bonus of 0.01 falling linearly to 0 over the run. A constant 0.01
# kept the gates random and ended worse (results/probes/pp_easy_t2_entropy001_s1); a constant
# 0.001 with a constant rate gave 9.56 +- 0.11 (experiments/pp_easy_tune.yaml). On hard the
# falling bonus sped up the first gains (experiments/pp_hard_same_ent.yaml, session 36).
# Result (session 36): seed 1 only, 9.07 steps (97.3% success) against 8.58 without the bonus:
# faster inside the gate warm-up, but the bonus on the gate heads kept 75-88% of the gates open
# after it, and the curve stayed behind; seeds 2-3 not run. experiments/pp_easy_ent_warm.yaml
# ends the bonus with the warm-up instead.
# About 17 minutes of one core per run. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_ent.yaml --threads 1
#   python3 scripts/pp_table.py results/runs/pp_easy_ent
out: results/runs/pp_easy_ent
jobs: 1
order: seeds
seeds: [1]
runs:
  - name: easy_ic3net_tarmac2_ent
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50, train.entropy_coef=0.01, train.entropy_coef_final=0]
