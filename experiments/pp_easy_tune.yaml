# Predator-Prey easy, IC3Net + TarMAC 2 rounds (same-step rounds, the easy config's default): two
# changes against the plateau at about 9.1 steps (seeds 1-2 of experiments/pp_same_step.yaml from
# update 2000 on) and the collapse of its seed 3 inside the gate warm-up (10.4 -> 14.6 steps while
# the policy entropy fell from 0.19 to 0.12; IC3Net's recipe has no entropy bonus):
#   easy_lr_decay: the learning rate falls linearly from 1e-3 to 1e-4 over the run;
#   easy_entropy:  an entropy bonus of 0.001. (0.01, the coefficient of the paper's actor-critic
#                  configs, kept the gates random, 68% open, and ended at 12.13 steps on seed 1
#                  against 9.17 without it: results/probes/pp_easy_t2_entropy001_s1.)
# Everything else as the easy row of experiments/pp_same_step.yaml (5000 updates, warm-up 2500),
# so the seeds compare one to one. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_tune.yaml
# Table and curves, beside the unchanged runs:
#   ./build/tarmac report results/runs/pp_same/easy_*/seed_* results/runs/pp_tune/*/seed_* --out results/pp_easy_tune \
#       --metric steps_taken --curve-metric env_steps_taken --group-by train.lr_final,train.entropy_coef
# Result (session 17; results/predator_prey.md "Learning-rate decay"): lr decay 8.95 +- 0.03 steps,
# entropy 0.001 9.56 +- 0.11, neither 11.51 +- 2.25.
out: results/runs/pp_tune
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_lr_decay
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, model.round_timing=same_step, train.lr_final=0.0001]
  - name: easy_entropy
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, model.round_timing=same_step, train.entropy_coef=0.001, train.lr_final=-1]
