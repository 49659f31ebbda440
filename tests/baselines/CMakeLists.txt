# Baselines (SAC, TD3, PPO, CDAU) and their shared math; one torch binary (a unity build: one
# header parse for all its files). The OU-noise tests live here too (CDAU is their only user).
finerl_test(NAME test_baselines SOURCES test_baseline_math.cpp test_baseline_agents.cpp test_baseline_scaling.cpp
  test_sac_engine.cpp
  DEPS finerl_algo finerl_env finerl_explore finerl_train TIMEOUT 1200 UNITY)
