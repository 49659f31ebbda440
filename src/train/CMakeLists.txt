# Trainer, evaluation protocol, metrics, checkpoints, grid and report. Torch-free: it drives agents through the
# Agent interface only.
finerl_library(finerl_train ALIAS train SOURCES
    evaluate.cpp grid.cpp metrics.cpp plan.cpp report_data.cpp report_plot.cpp report_write.cpp run_folder.cpp
    run_identity.cpp smoothness.cpp trainer.cpp
  DEPS finerl_core finerl_env finerl_agent_reference nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE_DEPS yaml-cpp)
