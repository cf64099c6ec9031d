# Predator-Prey hard, IC3Net + TarMAC 2-round with same-step rounds (model.round_timing:
# same_step, IC3Net's comm passes, which the paper's "same as IC3Net" suggests) and the recipe
# that made the next_step model: 7200 updates of 64 episodes, the rate falling linearly from 1e-3
# to 1e-4, the gates held open for the first 3600 (experiments/pp_hard_long_warm.yaml: 45.90
# steps on seed 1). Same-step rounds were tried on hard only at 1800 updates, where no 2-round
# model used its messages yet (results/predator_prey.md, "Same-step rounds"); on easy they are
# worth about 2 steps. Started in session 34; 2-3 hours of one core per run, so a run spans
# sessions: commit its checkpoint before stopping.
# Status (session 35): seeds 1 and 2 finished: seed 1 takes 38.27 steps (next_step: 45.90), seed 2
# 60.54 after a second collapse at update 6600-6650 (next_step: 45.58). Seed 1 continues in
# experiments/pp_hard_same_more_s1.yaml and pp_hard_same_big_s1.yaml; pp_hard_same_more_s2.yaml is ready. Seed 3 finished: 48.95 (next_step: 51.47).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_same_long.yaml
#   python3 scripts/pp_table.py results/runs/pp_hard_same_long
out: results/runs/pp_hard_same_long
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net_tarmac2_same
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, model.round_timing=same_step, train.lr_final=0.0001]
