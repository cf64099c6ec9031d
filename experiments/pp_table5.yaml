# Table 5, Predator-Prey (mixed mode): 3 settings x {commnet, ic3net, ic3net_tarmac,
# ic3net_tarmac2} x 3 seeds, at a budget this machine allows: about 15 minutes of one core per
# run (updates of 64 episodes; easy 5000 updates = about 5.4M environment steps, medium 1500 =
# 3.8M, hard 450 = 2.3M). IC3Net's published commands use at least 160M steps per run, so
# these runs are 1-3% of the paper's budget (docs/predator_prey.md, results/predator_prey.md).
# order: seeds, so that an unfinished sweep still has whole rows. The gated runs predate the
# gate warm-up that configs/pp/ now set (train.gate_warmup=0 repeats them; experiments/pp_easy_warm.yaml
# is the easy table with it).
# Run from the repository root:  ./build/tarmac sweep --spec experiments/pp_table5.yaml
# Report (one per setting, metric: steps taken, lower is better):
#   ./build/tarmac report results/runs/pp/easy_*/seed_* --out results/pp_easy --metric steps_taken \
#       --curve-metric env_steps_taken --paper-file experiments/paper_pp.yaml
out: results/runs/pp
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_commnet
    config: configs/pp/easy_commnet.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=100]
  - name: easy_ic3net
    config: configs/pp/easy_ic3net.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: easy_ic3net_tarmac
    config: configs/pp/easy_ic3net_tarmac.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [train.updates=5000, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0, model.round_timing=next_step, train.lr_final=-1]
  - name: medium_commnet
    config: configs/pp/medium_commnet.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=100]
  - name: medium_ic3net
    config: configs/pp/medium_ic3net.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: medium_ic3net_tarmac
    config: configs/pp/medium_ic3net_tarmac.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: medium_ic3net_tarmac2
    config: configs/pp/medium_ic3net_tarmac2.yaml
    overrides: [train.updates=1500, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0, model.round_timing=next_step, train.lr_final=-1]
  - name: hard_commnet
    config: configs/pp/hard_commnet.yaml
    overrides: [train.updates=450, train.log_interval=50, train.checkpoint_interval=100]
  - name: hard_ic3net
    config: configs/pp/hard_ic3net.yaml
    overrides: [train.updates=450, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: hard_ic3net_tarmac
    config: configs/pp/hard_ic3net_tarmac.yaml
    overrides: [train.updates=450, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0]
  - name: hard_ic3net_tarmac2
    config: configs/pp/hard_ic3net_tarmac2.yaml
    overrides: [train.updates=450, train.log_interval=50, train.checkpoint_interval=100, train.gate_warmup=0, model.round_timing=next_step, train.lr_final=-1]
