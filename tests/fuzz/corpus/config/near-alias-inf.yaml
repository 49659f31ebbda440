a: &x {b: 1, c: [1, 2]}
d: *x
train: {steps: 3e6, hf_cutoff_hz: .inf, log_every_s: -.inf, loss_warning: .nan}
