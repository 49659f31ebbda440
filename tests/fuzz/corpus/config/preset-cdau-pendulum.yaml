name: pendulum
algo: cdau
description: "CDAU on Pendulum (Table V noise, step size 0.01, learning start 1000)"
set:
  cdau.lr: 0.01
  cdau.theta: 7.5
  cdau.sigma: 1.5
  cdau.learning_starts: 1000
  cdau.hidden: [256, 256]
