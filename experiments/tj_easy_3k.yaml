# Table 3, Traffic Junction easy: 4 methods x 5 seeds at the configs' 3000 updates (960k steps),
# the first complete easy table (results/traffic_junction.md). experiments/tj_easy.yaml is the
# same at 9000 updates.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/tj_easy_3k.yaml
# Report:  ./build/tarmac report results/runs/tj_easy/*/seed_* --out results/tj_easy \
#              --paper-file experiments/paper_tj_easy.yaml
out: results/runs/tj_easy
jobs: 2
seeds: [1, 2, 3, 4, 5]
runs:
  - name: tarmac1
    config: configs/tj/easy_tarmac1.yaml
  - name: tarmac2
    config: configs/tj/easy_tarmac2.yaml
  - name: commnet
    config: configs/tj/easy_commnet.yaml
  - name: none
    config: configs/tj/easy_none.yaml
