# Paper Table 5, Predator-Prey, average steps to finish an episode (lower is better; for
# `tarmac report --paper-file`). The paper has no 2-round number for the medium setting.
easy_commnet: 9.1
easy_ic3net: 8.9
easy_ic3net_tarmac: 8.31
easy_ic3net_tarmac2: 7.24
medium_commnet: 13.1
medium_ic3net: 13.0
medium_ic3net_tarmac: 12.74
hard_commnet: 76.5
hard_ic3net: 52.4
hard_ic3net_tarmac: 41.67
hard_ic3net_tarmac2: 35.57
