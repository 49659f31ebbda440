finerl_test(NAME test_hrl_core SOURCES test_quantile.cpp test_subgoal_threshold.cpp test_hindsight.cpp
  DEPS finerl_hrl_core TIMEOUT 120)
# The hierarchies (LibTorch): control loop, replay contents, SRD hook, test episodes, exact resume, bad input.
finerl_test(NAME test_hrl SOURCES test_hierarchy.cpp DEPS finerl_algo finerl_train finerl_env TIMEOUT 600)
