finerl_test(NAME test_hrl_core SOURCES test_quantile.cpp test_subgoal_threshold.cpp test_hindsight.cpp
  DEPS finerl_hrl_core TIMEOUT 120)
