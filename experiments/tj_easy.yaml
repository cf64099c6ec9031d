# Table 3, Traffic Junction easy: 4 methods x 5 seeds.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/tj_easy.yaml
# Report:  ./build/tarmac report runs/tj_easy/*/seed_* --out results/tj_easy \
#              --paper-file experiments/paper_tj_easy.yaml
out: runs/tj_easy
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
