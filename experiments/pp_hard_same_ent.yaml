# Predator-Prey hard, IC3Net + TarMAC 2-round with same-step rounds: experiments/pp_hard_same_long.yaml
# with one change, an entropy bonus of 0.01 falling linearly to 0 over the run (0.005 at the end of
# the gate warm-up). In pp_hard_same_long the action entropy fell to 0.12-0.40 within 600 updates
# and 3 of the 5 collapses in 3 seeds came with a sudden drop in it; seeds 2 and 3 collapsed
# (60.54 and 48.95 steps against seed 1's 38.27). On easy, a bonus of 0.01 kept the entropy near
# 1.4 and left the curve the same within noise (docs/predator_prey.md). Started in session 36;
# 2-3 hours of one core per run: resumable, commit its checkpoint before stopping.
# Result (session 37): 35.95, 34.00 and 35.12 steps (seeds 1-3), 35.03 ± 0.57 over 3 seeds
# against the paper's 35.57; seed 2 is models/pp_hard_ic3net_tarmac2.pt;
# results/predator_prey.md, "An entropy bonus on hard".
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_same_ent.yaml --threads 1
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_same_ent/hard_ic3net_tarmac2_same_ent/seed_*
out: results/runs/pp_hard_same_ent
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: hard_ic3net_tarmac2_same_ent
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=7200, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=3600, model.round_timing=same_step, train.lr_final=0.0001, train.entropy_coef=0.01, train.entropy_coef_final=0]
