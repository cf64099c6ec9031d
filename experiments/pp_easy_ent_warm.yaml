# Predator-Prey easy, IC3Net + TarMAC 2-round: experiments/pp_easy_long.yaml (10000 updates, the
# rate falling from 1e-3 to 1e-4, gates open for the first 2500; 8.77 +- 0.12 steps over 3 seeds)
# with an entropy bonus only inside the gate warm-up: 0.01 falling linearly to 0 at update 2500
# (train.entropy_coef_updates), so it acts on the action head alone. Spread over the whole run
# (experiments/pp_easy_ent.yaml) it sped up the warm-up but kept the gates partly shut after it
# and ended worse on seed 1 (9.07 against 8.58).
# Result (session 36): seed 1 only, 8.84 steps (97.4% success, 99.98% of gates open) against 8.58
# without the bonus: ahead up to update 3000 (9.69 training steps over 2050-3000 against 11.97),
# behind from 5000 on (9.26 over 5050-6000 against 8.97); seeds 2-3 not run.
# About 17 minutes of one core per run. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_ent_warm.yaml --threads 1
#   python3 scripts/pp_table.py results/runs/pp_easy_ent_warm
out: results/runs/pp_easy_ent_warm
jobs: 1
order: seeds
seeds: [1]
runs:
  - name: easy_ic3net_tarmac2_ent_warm
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50, train.entropy_coef=0.01, train.entropy_coef_final=0, train.entropy_coef_updates=2500]
