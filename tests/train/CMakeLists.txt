# Trainer, metrics, checkpoints and resume, end to end with the torch-free random agent.
finerl_test(NAME test_train SOURCES test_trainer.cpp test_metrics.cpp test_agent_hooks.cpp DEPS finerl_train finerl_env finerl_agent_reference)
