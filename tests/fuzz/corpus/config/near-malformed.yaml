train: {steps: 10
