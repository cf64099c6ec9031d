# Paper Table 3, Traffic Junction hard, success rate in % (for `tarmac report --paper-file`).
none: 74.1
commnet: 78.9
tarmac1: 84.6
tarmac2: 97.1
