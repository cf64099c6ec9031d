# Predator-Prey easy, IC3Net + TarMAC 2-round with the prey taking part in communication
# (env.prey_comm=true, IC3Net's --enemy_comm): the prey sends messages and chooses its gate, and
# is paid 0.05 per step until a predator reaches it. The paper describes its mixed setting this
# way ("The prey gets 0.05 per timestep only till the first predator reaches it, so it has
# incentive to not communicate its location", section 5.4), while the shipped configs, like
# IC3Net's README commands, leave the prey silent. A test of whether that is where the paper's
# 7.24 steps come from: our easy model levels off at 8.6-9.0 steps, and loses its time in the
# search (results/predator_prey.md, "Where the easy steps go"), which the prey's messages, if
# heard, would cut short. Everything else is configs/pp/easy_ic3net_tarmac2.yaml (same-step
# rounds, 5000 updates, gates open for the first 2500, the rate falling to 1e-4; 8.98, 8.95 and
# 8.90 steps on seeds 1-3 without the prey's messages, results/runs/pp_tune/easy_lr_decay).
# Result, seed 1 (session 23): with the warm-up, 4.8 training steps while every gate is held open
# (the predators read the prey's cell; the oracle takes 4.68), then the prey falls silent (0.8% of
# its gates open) and the run ends at 13.29 steps; without it, the prey is silent from the start
# (0.0%) and the model takes 8.81 (results/predator_prey.md, "The prey in the conversation").
# Run from the repository root:
#   ./build/tarmac sweep --spec experiments/pp_easy_prey_comm.yaml --seeds 1
#   python3 scripts/pp_table.py results/runs/pp_easy_prey_comm
out: results/runs/pp_easy_prey_comm
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: easy_ic3net_tarmac2
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [env.prey_comm=true, train.log_interval=50, train.checkpoint_interval=50]
  # IC3Net's own recipe in this respect: no warm-up, every gate trained from the first update, so
  # the prey can fall silent before the predators learn to read it.
  - name: easy_ic3net_tarmac2_nowarm
    config: configs/pp/easy_ic3net_tarmac2.yaml
    overrides: [env.prey_comm=true, train.gate_warmup=0, train.log_interval=50, train.checkpoint_interval=50]
