# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 1: 2000 updates more of 256 episodes at a
# constant 5e-5, from seed 1's checkpoint after 620 updates of experiments/pp_hard_big_s1.yaml
# (results/predator_prey.md, "256 episodes per update"), where seed 3's training was still falling.
# Status (session 34): stopped at update 660, its training level; 37.62 steps (eval_update660.json) against
# 36.34 at the start, no gain (results/predator_prey.md, "640-660 updates more of 256 episodes"). Its
# checkpoint is committed and the sweep resumes from it.
# Resumable (commit its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_big2_s1.yaml
#   python3 scripts/pp_windows.py --window 220 --gates-from 0 results/runs/pp_hard_big2_s1/hard_ic3net_tarmac2_big2/seed_1
out: results/runs/pp_hard_big2_s1
jobs: 1
order: configs
seeds: [1]
runs:
  - name: hard_ic3net_tarmac2_big2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=results/runs/pp_hard_big_s1/hard_ic3net_tarmac2_big/seed_1/checkpoint.pt, train.num_envs=256, train.updates=2000, train.gate_warmup=0, train.lr=0.00005, train.lr_final=-1, train.log_interval=20, train.checkpoint_interval=20]
