# Predator-Prey easy with IC3Net's recurrent cell: an LSTM (model.rnn=lstm) instead of the
# paper's GRU. The paper trains IC3Net + TarMAC "keeping the rest of the architecture and
# training details the same as IC3Net", and IC3Net's comm.py steps an LSTMCell. Each run is its
# GRU row with only the cell changed:
# - easy_ic3net_tarmac2: configs/pp/easy_ic3net_tarmac2.yaml (same-step rounds, 5000 updates,
#   gates open for the first 2500, the rate falling to 1e-4); with the GRU 8.98, 8.95 and 8.90
#   steps on seeds 1-3 (results/runs/pp_tune/easy_lr_decay); the paper reports 7.24.
# - easy_ic3net: the easy_ic3net row of experiments/pp_easy_lr.yaml; with the GRU 10.21, 10.37
#   and 9.99 (results/runs/pp_easy_lr); the paper reports 8.9.
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_lstm.yaml
#   python3 scripts/pp_table.py results/runs/pp_easy_lstm
out: results/runs/pp_easy_lstm
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [model.rnn=lstm, train.log_interval=50, train.checkpoint_interval=50]
  - name: easy_ic3net
    config: configs/pp/easy_ic3net.yaml
    overrides: [model.rnn=lstm, train.updates=5000, train.log_interval=50, train.checkpoint_interval=50, train.gate_warmup=2500, train.lr_final=0.0001]
