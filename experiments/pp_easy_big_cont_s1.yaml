# Predator-Prey easy, IC3Net + TarMAC 2-round, seed 1: the hard setting's last lever on easy.
# From seed 1's checkpoint after the 10000 updates of experiments/pp_easy_long.yaml (8.58 steps,
# the best easy model), 2000 updates more of 256 episodes at a constant 5e-5, as
# experiments/pp_hard_big_s1.yaml does on hard (results/predator_prey.md, "256 episodes per
# update"). The starting checkpoint was retrained in session 34 from that run's config.yaml.
# Result (session 34): 8.65 steps against 8.58 at the start (8.68 over three evaluation seeds
# for both), training level at 8.62-8.67: no gain (results/predator_prey.md, "256 episodes per
# update at 5e-5 on easy").
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_big_cont_s1.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_big_cont_s1
out: results/runs/pp_easy_big_cont_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: easy_ic3net_tarmac2_big_cont
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_easy_long/easy_ic3net_tarmac2/seed_1/checkpoint.pt, train.num_envs=256, train.updates=2000, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
