# Predator-Prey easy, IC3Net + TarMAC 2-round at IC3Net's training budget. IC3Net's command for
# easy Predator-Prey (its README: 16 processes x batch 500 steps, epoch size 10, 2000 epochs) makes
# 20000 updates of about 8000 environment steps, about 160M steps; our easy runs so far used
# 6.9M (10000 updates of 64 episodes, 8.77 +- 0.12 steps over 3 seeds) and 15.6M (3000 updates of
# 512 episodes, 8.80 on seed 1), and levelled out at 8.6-8.9 training steps. This spec asks whether
# the paper's budget moves that plateau: the recipe of configs/pp/easy_ic3net_tarmac2.yaml
# (same-step rounds, the rate falling linearly from 1e-3 to 1e-4 over the run) with 800 episodes
# per update (about 8000 environment steps at 10 steps per episode) for 20000 updates, the gates
# held open for the first 2500. IC3Net (paper 8.9; ours 10.19 at 5000 updates of 64 episodes,
# results/predator_prey.md "The same decay for the other easy methods") has the same recipe, to
# tell whether our IC3Net reaches the figure of IC3Net's code at IC3Net's budget. About 0.6-1.2 s
# per update on one core: resumable, commit the checkpoints before stopping. Status (session 41):
# the 2-round run finished, 8.24 steps on the 1000 evaluation episodes (1.03 above the proven best
# search on the same episodes, results/predator_prey.md "At IC3Net's budget"); seed 2 of it stopped
# after update 3150 and IC3Net seed 1 after update 8250; both resume. Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_budget.yaml --threads 1 --seeds 1
#   python3 scripts/pp_windows.py --window 2000 --gates-from 2500 results/runs/pp_easy_budget/*/seed_1
out: results/runs/pp_easy_budget
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2_budget
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.num_envs=800, train.updates=20000, train.gate_warmup=2500, train.log_interval=25, train.checkpoint_interval=50]
  - name: easy_ic3net_budget
    config: configs/pp/easy_ic3net.yaml
    overrides: [train.num_envs=800, train.updates=20000, train.gate_warmup=2500, train.lr_final=0.0001, train.log_interval=25, train.checkpoint_interval=50]
