# Table 4 with the spawn curriculum (docs/house_nav.md "Spawn curriculum"; not in the paper):
# {none, mean, tarmac} x 3 seeds, the budget and overrides of experiments/house_table4.yaml
# (32x32 frames, 600 updates of 4 episodes), plus: agents start within 2 m (shortest path) of
# the fireplace for the first 50 updates, the limit widening to the whole house by update 450;
# the last 150 updates and the final evaluation (1000 episodes) use the task's own start
# distribution. Episodes that end early make these runs use fewer environment steps than
# house_table4's.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/house_curriculum.yaml
# Table:  python3 scripts/house_table.py results/runs/house_curriculum
out: results/runs/house_curriculum
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: none
    config: configs/house/none.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000, env.spawn_dist_min=2, env.curr_start=50, env.curr_end=450]
  - name: mean
    config: configs/house/mean.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000, env.spawn_dist_min=2, env.curr_start=50, env.curr_end=450]
  - name: tarmac
    config: configs/house/tarmac.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000, env.spawn_dist_min=2, env.curr_start=50, env.curr_end=450]
