# Trainer, evaluation protocol, metrics, checkpoints, grid and report. Torch-free: it drives agents through the
# Agent interface only.
file(GLOB FINERL_TRAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
finerl_library(finerl_train ALIAS train SOURCES ${FINERL_TRAIN_SOURCES}
  DEPS finerl_core finerl_env finerl_agent_reference nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE_DEPS yaml-cpp)
