# Predator-Prey hard, IC3Net and IC3Net + TarMAC 1-round with the recipe of
# experiments/pp_hard_same_ent.yaml: 7200 updates, the rate falling from 1e-3 to 1e-4, the gates
# held open for the first 3600, and an entropy bonus of 0.01 falling linearly to 0 over the run
# (same-step rounds change nothing with one round). With that bonus the 2-round model takes
# 34.00 and 35.12 steps on seeds 2 and 3, against 60.54 and 48.95 without it; this spec asks
# whether the bonus helps the other methods as much, so that Table 5's hard column and Figure 5
# compare one recipe again (without the bonus: IC3Net 56.45 ± 2.14, 1-round 60.38 ± 8.30).
# Started in session 37; 1-2 hours of one core per run: resumable, commit its checkpoints
# before stopping. Status (session 39): all 3 seeds of both finished: IC3Net 38.72, 39.57 and 36.80
# steps, 38.36 +- 0.82 (paper 52.4); 1-round 35.76, 36.36 and 37.84, 36.65 +- 0.62 (paper 41.67);
# the 2-round model 35.03 +- 0.57 (paper 35.57). Both attention models' means over the seeds are
# ahead of IC3Net's in every 600-update window (results/predator_prey.md, "The same bonus for hard
# IC3Net and 1-round"; Figure 5: results/pp_hard_ent/curves.png, from the report command below).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_ent_others.yaml --threads 1
#   python3 scripts/pp_windows.py --window 600 --gates-from 3600 results/runs/pp_hard_ent_others/*/seed_*
#   ./build/tarmac report results/runs/pp_hard_same_ent/*/seed_* results/runs/pp_hard_ent_others/*/seed_* \
#       --out results/pp_hard_ent --metric steps_taken --curve-metric env_steps_taken \
#       --paper-file experiments/paper_pp_hard_ent.yaml
out: results/runs/pp_hard_ent_others
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net_ent
    config: configs/pp/hard_ic3net.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, train.lr_final=0.0001, train.entropy_coef=0.01, train.entropy_coef_final=0]
  - name: hard_ic3net_tarmac_ent
    config: configs/pp/hard_ic3net_tarmac.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, train.lr_final=0.0001, train.entropy_coef=0.01, train.entropy_coef_final=0]
