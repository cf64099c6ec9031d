# Table 3, Traffic Junction easy: 4 methods x 5 seeds, trained 3x longer than the configs' 3000
# updates (9000 updates, 2.88M environment steps): at 3000 updates the learning curves still rise
# (results/traffic_junction.md), and TarMAC 1-round seed 5 went from 87.4% to 99.9%.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/tj_easy.yaml
# Report:  ./build/tarmac report results/runs/tj_easy_9k/*/seed_* --out results/tj_easy_9k \
#              --paper-file experiments/paper_tj_easy.yaml
out: results/runs/tj_easy_9k
jobs: 2
order: seeds
seeds: [1, 2, 3, 4, 5]
runs:
  - name: tarmac1
    config: configs/tj/easy_tarmac1.yaml
    overrides: [train.updates=9000]
  - name: tarmac2
    config: configs/tj/easy_tarmac2.yaml
    overrides: [train.updates=9000]
  - name: commnet
    config: configs/tj/easy_commnet.yaml
    overrides: [train.updates=9000]
  - name: none
    config: configs/tj/easy_none.yaml
    overrides: [train.updates=9000]
