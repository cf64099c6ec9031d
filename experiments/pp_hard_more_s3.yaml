# Predator-Prey hard, IC3Net + TarMAC 2-round: experiments/pp_hard_more.yaml on a second seed.
# That spec trains the seed-1 model of experiments/pp_hard_long_warm.yaml 3600 updates more at a
# constant 1e-4 (45.90 -> 43.06 steps). This one does the same from the final checkpoint of seed 3
# of the same spec (results/runs/pp_hard_long_warm/hard_ic3net_tarmac2/seed_3, 51.47 steps,
# committed with git add -f as the starting point), to see whether the gain holds on a seed that
# collapsed inside its warm-up and ended 5.6 steps behind seed 1.
# About 1 s per update on one core beside a second run: 1 hour, resumable.
# Result (session 28): 47.08 steps (63.2% success; 74.18 with its messages zeroed, 77.32
# shuffled), 4.39 fewer than its start (results/predator_prey.md, "7200 updates more again, for
# seeds 1, 2 and 3").
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more_s3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more_s3/hard_ic3net_tarmac2_more/seed_3
out: results/runs/pp_hard_more_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_more
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_long_warm/hard_ic3net_tarmac2/seed_3/checkpoint.pt, train.updates=3600, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
