# Predator-Prey hard, IC3Net + TarMAC 2-round, seed 3: a fourth continuation.
# experiments/pp_hard_more3_s3.yaml took seed 3 from 40.88 to 38.56 steps in 7200 updates more at
# a constant 1e-4, its last 600-update window its lowest (37.65 training steps). This run starts
# from that run's final checkpoint, shipped as models/pp_hard_ic3net_tarmac2_more3_s3.pt, and
# trains 7200 updates more at the same rate with the gates trained (18.5M environment steps;
# 98.3M in all for this seed, against about 160M for IC3Net's published runs).
# Result (session 31): 39.40 steps (83.4% success; 75.45 zeroed, 76.81 shuffled; 37.71 and
# 38.68 on evaluation seeds 11 and 12), 0.83 more than its start: no gain; its best training
# window is early (36.20 over updates 1250-1800) (results/predator_prey.md, "A fourth
# continuation of seed 3"). Its final checkpoint is committed.
# About 0.4 s per update alone with --threads 2, 0.7-1 s beside a second run; resumable (commit
# its checkpoint with git add -f before stopping).
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_hard_more4_s3.yaml
#   python3 scripts/pp_windows.py --window 600 --gates-from 0 results/runs/pp_hard_more4_s3/hard_ic3net_tarmac2_more4/seed_3
out: results/runs/pp_hard_more4_s3
jobs: 1
order: configs
seeds: [3]
runs:
  - name: hard_ic3net_tarmac2_more4
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.init_from=models/pp_hard_ic3net_tarmac2_more3_s3.pt, train.updates=7200, train.gate_warmup=0, train.lr=0.0001, train.lr_final=-1, train.log_interval=50, train.checkpoint_interval=50]
