# Predator-Prey easy, IC3Net + TarMAC 2-round: experiments/pp_easy_long.yaml (10000 updates, the
# rate falling from 1e-3 to 1e-4, gates open for the first 2500; 8.77 +- 0.12 steps over 3 seeds)
# with each predator trained on the mean of its own return and the team's mean return
# (train.mean_ratio=0.5; IC3Net's individual returns are 0, fully shared 1). The plan that is
# best for the team's mean return is also fast for the team (8.03 expected steps on the first 10
# evaluation starts), and the learnt policy is behind on that return (mean arrival 7.43 against
# 6.62 for the greedy search with perfect messages; results/predator_prey.md, "The reward and
# the metric on easy agree"); fully shared returns found the prey sooner but gathered slower at
# 5000 updates (9.31 steps against 8.98). This probe asks whether half-shared returns keep the
# gathering and shorten the search.
# Result (session 39): seed 1 only, 8.89 steps (98.2% success) against 8.58: faster at first
# (9.69 training steps over updates 2050-3000 against 11.97), the same plateau at the end; the
# prey found later (6.47 steps against 6.14). Seeds 2-3 not run.
# About 17 minutes of one core per run. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_half_shared.yaml --threads 1 --seeds 1
#   python3 scripts/pp_table.py results/runs/pp_easy_half_shared
out: results/runs/pp_easy_half_shared
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2_half_shared
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50, train.mean_ratio=0.5]
