# Table 4, house navigation find[fireplace] (4 agents; stands in for House3D): {none, mean,
# tarmac} x 3 seeds, at a budget this machine allows. Overrides: 32x32 frames with a matching
# conv encoder (16:4:2,32:3:2,32:3:2: 32x32 -> 15x15 -> 7x7 -> 3x3), about twice the speed of the
# configs' 64x64 (docs/house_nav.md), and 600 updates of 4 episodes (at most 1.2M environment
# steps, about 26 min of one core per run with two runs sharing the idle 2 cores, so that the 9 runs fit one session). The 500-step limit and every rule are the configs'.
# Final evaluation: 1000 episodes (the configs' 100 leave a success rate of a few percent within
# noise). The session-6 runs trained with eval.episodes=100 and were then re-evaluated on 1000
# episodes of the same evaluation seed (results/house_nav.md gives the command); their config.yaml
# says 1000, as this spec now does, and their success and steps at 100 episodes were reproduced
# exactly by that command.
# Run from the repository root:  ./build/tarmac sweep --spec experiments/house_table4.yaml
# Report (success, then steps):
#   ./build/tarmac report results/runs/house/*/seed_* --out results/house --paper-file experiments/paper_house.yaml
#   ./build/tarmac report results/runs/house/*/seed_* --out results/house_steps --metric steps_taken --curve-metric env_steps_taken
out: results/runs/house
jobs: 2
order: seeds
seeds: [1, 2, 3]
runs:
  - name: none
    config: configs/house/none.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000]
  - name: mean
    config: configs/house/mean.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000]
  - name: tarmac
    config: configs/house/tarmac.yaml
    overrides: [env.width=32, env.height=32, model.image=32x32x3, "model.conv_layers=16:4:2,32:3:2,32:3:2", train.updates=600, train.checkpoint_interval=20, eval.episodes=1000]
