# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 2: half of each predator's return shared.
# The 2-round models flock while they search: on 1000 replayed episodes of seed 1's 37.50-step
# model the predators' mean pairwise distance falls from 13.3 cells at the start to 3.7 after 30
# steps of episodes where no predator has seen the prey, and 101 of its 131 failed episodes never
# see it. With individual returns a predator gains from staying near the others (a short walk
# once one of them finds the prey) and nothing from the cells it alone would cover. This run
# starts from seed 2's checkpoint after the 3600 updates at 3e-5 (experiments/pp_hard_lowlr_s2.yaml)
# and trains 2400 updates more at the same constant 3e-5 with train.mean_ratio=0.5 (IC3Net's
# --mean_ratio: each return is half its own, half the mean of all predators'). mean_ratio=1 at
# 1e-4 came apart on hard in session 24.
# Result (session 33): 38.40 steps (82.9% success; 37.92 and 37.46 on evaluation seeds 11 and 12), against
# 38.32 at the start; the predators still flock.
# See results/predator_prey.md, "Half-shared returns".
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_coop_s2.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_coop_s2/hard_ic3net_tarmac2_coop/seed_2
out: results/runs/pp_hard_coop_s2
jobs: 1
order: configs
seeds: [2]
runs:
  - name: hard_ic3net_tarmac2_coop
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_lowlr_s2/hard_ic3net_tarmac2_lowlr/seed_2/checkpoint.pt, train.updates=2400, train.gate_warmup=0, train.lr=0.00003, train.lr_final=-1, train.mean_ratio=0.5, train.log_interval=50, train.checkpoint_interval=50]
