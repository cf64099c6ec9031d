# Table 4 at ten times the budget of experiments/house_curriculum.yaml: {tarmac, none, mean} x 3
# seeds, 1500 updates of 16 houses each (at most 12M environment steps per run, against 1.2M),
# 32x32 frames and the conv encoder of house_table4. 16 houses per update ran at 1105 env-steps/s
# against 604 with 4 (results/house_nav.md, "Throughput"). The spawn curriculum covers the same
# episodes as in house_curriculum (it starts to widen after 200 episodes and reaches the whole
# house after 1800: updates 13 and 113 here), so the first 1.2M environment steps are comparable
# with those runs; the remaining 90% of training uses the task's own starts. About 3 hours of one
# core per run, so a run spans sessions: commit its checkpoint before a session ends.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/house_long.yaml
# Table:  python3 scripts/house_table.py results/runs/house_long
# The three runs share one override list (a YAML anchor, &house_long).
out: results/runs/house_long
jobs: 1
order: seeds
seeds: [1, 2, 3]
runs:
  - name: tarmac
    config: configs/house/tarmac.yaml
    overrides: &house_long [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.num_envs=16, train.updates=1500, train.checkpoint_interval=10, eval.episodes=1000, env.spawn_dist_min=2, env.curr_start=13, env.curr_end=113]
  - name: none
    config: configs/house/none.yaml
    overrides: *house_long
  - name: mean
    config: configs/house/mean.yaml
    overrides: *house_long
