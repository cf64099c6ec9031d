# Predator-Prey easy, IC3Net + TarMAC 2-round: experiments/pp_easy_long.yaml (10000 updates, the
# rate falling from 1e-3 to 1e-4, gates open for the first 2500; 8.77 +- 0.12 steps over 3 seeds)
# with the advantages normalised over each update's batch (train.normalize_advantages=true; IC3Net's
# trainer does not). The learnt policy is behind on its own return (mean arrival 7.43 against 6.62
# for the greedy search with perfect messages; results/predator_prey.md, "The reward and the metric
# on easy agree"), a local optimum of the learning; this probe asks whether a better-scaled policy
# gradient leaves it.
# Result (session 39): seed 1 only, 8.87 steps (97.9% success) against 8.58: faster at first
# (10.42 training steps over updates 2050-3000 against 11.97), the same plateau at the end; the
# prey found later (6.57 steps against 6.14). Seeds 2-3 not run.
# About 17 minutes of one core per run. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_norm_adv.yaml --threads 1 --seeds 1
#   python3 scripts/pp_table.py results/runs/pp_easy_norm_adv
out: results/runs/pp_easy_norm_adv
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2_norm_adv
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50, train.normalize_advantages=true]
