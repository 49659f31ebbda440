# Properties every registered agent must have (LibTorch: all agents in one binary).
finerl_test(NAME test_agents SOURCES test_agent_state.cpp DEPS finerl_algo finerl_env TIMEOUT 900)
