# Table 3, Traffic Junction hard: 4 methods x 3 seeds (5 for easy; hard is limited by compute,
# about 1 hour per run per core). tarmac2 first: it is the headline number and the shipped model.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/tj_hard.yaml
out: results/runs/tj_hard
jobs: 2
# One seed of every method before the next seed, so that a partial sweep already compares them.
order: seeds
seeds: [1, 2, 3]
runs:
  - name: tarmac2
    config: configs/tj/hard_tarmac2.yaml
  - name: tarmac1
    config: configs/tj/hard_tarmac1.yaml
  - name: commnet
    config: configs/tj/hard_commnet.yaml
  - name: none
    config: configs/tj/hard_none.yaml
