# Paper Table 4, House3D find[fireplace] (4 agents), success rate in % (for
# `tarmac report --paper-file`). Average steps: none 186.5, mean 101.3, tarmac 82.5.
none: 62.1
mean: 64.3
tarmac: 68.9
