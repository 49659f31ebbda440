# Agents. Split into three libraries so the torch-free reference agent can be tested without LibTorch, and so the
# ACER family and the baselines build independently.
finerl_library(finerl_agent_reference ALIAS agent_reference
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/random_agent.cpp DEPS finerl_core finerl_env)

file(GLOB FINERL_ACER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acer*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/susacer*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/presets*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/common*.cpp)
file(GLOB FINERL_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sac*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/td3*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ppo*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cdau*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/baseline*.cpp)
finerl_library(finerl_algo_acer ALIAS algo_acer SOURCES ${FINERL_ACER_SOURCES}
  DEPS finerl_nn finerl_replay finerl_explore finerl_env)
finerl_library(finerl_algo_baselines ALIAS algo_baselines SOURCES ${FINERL_BASELINE_SOURCES}
  DEPS finerl_nn finerl_replay finerl_explore finerl_env finerl_algo_acer)
finerl_library(finerl_algo ALIAS algo SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp
  DEPS finerl_agent_reference finerl_algo_acer finerl_algo_baselines)
