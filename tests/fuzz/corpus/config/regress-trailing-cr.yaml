train:
  steps: 0 te00 s
ps: 200