# Predator-Prey easy, IC3Net + TarMAC 2-round: experiments/pp_easy_long.yaml (10000 updates, the
# rate falling from 1e-3 to 1e-4, gates open for the first 2500; 8.77 +- 0.12 steps over 3 seeds)
# with one change to the reward, not the paper's: a predator on the prey keeps paying the step
# penalty (env.on_prey_reward=-0.05 instead of IC3Net's 0), so each predator's return is
# -0.05 x the episode's steps, the metric itself. With IC3Net's individual returns a predator is
# paid for its own arrival only, and the learnt predators search as a flock, which makes the
# gathering short and the search long (results/predator_prey.md, "Where the easy steps go");
# this probe asks whether that incentive is what separates our 8.6-9.0 from the paper's 7.24.
# Result (session 38): seed 1 only, 17.36 steps (18.5% success) against 8.58: the predators
# never learn to search (training 17.2-17.4 steps from update 2500 on); seeds 2-3 not run.
# About 17 minutes of one core per run (30 beside two other runs). Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_team_time.yaml --threads 1
#   python3 scripts/pp_table.py results/runs/pp_easy_team_time
out: results/runs/pp_easy_team_time
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2_team_time
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=10000, train.log_interval=50, train.checkpoint_interval=50, env.on_prey_reward=-0.05]
