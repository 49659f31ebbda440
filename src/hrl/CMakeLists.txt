# Goal-conditioned hierarchies (HAC, HiTS) and the subgoal thresholds (SRD, ASRD); docs/hrl.md.
# finerl_hrl_core: the torch-free pieces (subgoal thresholds), tested without LibTorch.
finerl_library(finerl_hrl_core ALIAS hrl_core SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/subgoal_threshold.cpp
  DEPS finerl_core finerl_env finerl_replay)
# The torch library finerl_hrl (the HAC and HiTS agents) is appended below.
finerl_library(finerl_hrl ALIAS hrl
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hierarchy_config.cpp ${CMAKE_CURRENT_SOURCE_DIR}/hierarchy.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/hierarchy_state.cpp
  DEPS finerl_hrl_core finerl_algo_baselines finerl_env UNITY)
