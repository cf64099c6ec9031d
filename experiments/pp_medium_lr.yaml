# Predator-Prey medium, IC3Net + TarMAC 2 rounds (the paper's round timing): does the learning-rate
# decay that helped easy (experiments/pp_easy_tune.yaml: 8.95 +- 0.03 against 11.51 +- 2.25 steps)
# help medium too? The medium 2-round row of experiments/pp_medium_warm.yaml (1500 updates, the
# gates open for the first 750; 24.14 +- 1.83 steps over 3 seeds) with the learning rate falling
# linearly from 1e-3 to 1e-4 over the run. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_medium_lr.yaml
# Table and curves, beside the constant-rate runs:
#   ./build/tarmac report results/runs/pp_warm/medium_ic3net_tarmac2/seed_* results/runs/pp_lr/*/seed_* \
#       --out results/pp_medium_lr --metric steps_taken --curve-metric env_steps_taken --group-by train.lr_final
out: results/runs/pp_lr
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: medium_ic3net_tarmac2_lr_decay
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=750, model.round_timing=next_step, train.lr_final=0.0001]
