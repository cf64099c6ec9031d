# Paper Table 5, hard Predator-Prey (average steps to finish an episode, lower is better), keyed
# by the run names of experiments/pp_hard_same_ent.yaml and experiments/pp_hard_ent_others.yaml
# (the entropy-bonus recipe), for `tarmac report --paper-file`.
hard_ic3net_ent: 52.4
hard_ic3net_tarmac_ent: 41.67
hard_ic3net_tarmac2_same_ent: 35.57
