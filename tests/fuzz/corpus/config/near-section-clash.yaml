train: 5
train.steps: 6
