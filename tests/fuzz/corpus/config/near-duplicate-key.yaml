train:
  steps: 100
  steps: 200
