# Paper Table 3, Traffic Junction easy, success rate in % (for `tarmac report --paper-file`).
none: 84.9
commnet: 99.7
tarmac1: 99.9
tarmac2: 99.9
