# Agents. Split into three libraries so the torch-free reference agent can be tested without LibTorch, and so the
# ACER family and the baselines build independently.
finerl_library(finerl_agent_reference ALIAS agent_reference
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/random_agent.cpp DEPS finerl_core finerl_env)

# Explicit source lists (no GLOB): a new agent adds its .cpp here and one line in its family's registry file
# (acer/acer_registry.cpp or baselines/baseline_registry.cpp). Headers are in include/finerl/algo/.
set(D ${CMAKE_CURRENT_SOURCE_DIR})
# Torch-free pieces both families use (the observation normaliser).
finerl_library(finerl_algo_common ALIAS algo_common SOURCES ${D}/running_mean_std.cpp DEPS finerl_core)
# The deterministic policy as plain data and its torch-free writers (JSON, C++ header); the TorchScript writer
# is the one piece of deployment that needs LibTorch, in a library of its own.
finerl_library(finerl_policy ALIAS policy SOURCES ${D}/policy.cpp ${D}/policy_export.cpp
  DEPS finerl_core PRIVATE_DEPS nlohmann_json::nlohmann_json)
finerl_library(finerl_policy_torchscript ALIAS policy_torchscript SOURCES ${D}/policy_torchscript.cpp
  DEPS finerl_policy ${TORCH_LIBRARIES})
finerl_library(finerl_algo_acer ALIAS algo_acer
  SOURCES ${D}/acer/common.cpp ${D}/acer/acer.cpp ${D}/acer/acer_n.cpp ${D}/acer/acerac.cpp
          ${D}/acer/acerac2020.cpp ${D}/acer/susacer.cpp ${D}/acer/acer_registry.cpp ${D}/presets.cpp
  DEPS finerl_algo_common finerl_policy finerl_nn finerl_replay finerl_explore finerl_env UNITY)
finerl_library(finerl_algo_baselines ALIAS algo_baselines
  SOURCES ${D}/baselines/baseline_common.cpp ${D}/baselines/dense_twin_q.cpp ${D}/baselines/sac.cpp
          ${D}/baselines/td3.cpp
          ${D}/baselines/ppo.cpp ${D}/baselines/cdau.cpp ${D}/baselines/baseline_registry.cpp
  DEPS finerl_algo_common finerl_policy finerl_nn finerl_replay finerl_explore finerl_env UNITY)
# The registry (composition root) also lists the hierarchies of src/hrl/ (finerl_hrl, defined after this folder).
finerl_library(finerl_algo ALIAS algo SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp
  DEPS finerl_agent_reference finerl_algo_acer finerl_algo_baselines finerl_hrl)

# Presets (docs/presets.md): every presets/<algo>/<name>.yaml embedded as a string into finerl_algo_acer, so a
# run needs no preset file on disk. Regenerated when a preset file changes (re-run cmake after adding a new
# file).
file(GLOB_RECURSE FINERL_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/presets/*.yaml)
set(FINERL_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/presets_embedded.cpp)
add_custom_command(OUTPUT ${FINERL_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/presets -DOUT=${FINERL_PRESETS_CPP}
          -P ${PROJECT_SOURCE_DIR}/presets/embed.cmake
  DEPENDS ${FINERL_PRESET_FILES} ${PROJECT_SOURCE_DIR}/presets/embed.cmake
  COMMENT "Embedding presets/*.yaml")
target_sources(finerl_algo_acer PRIVATE ${FINERL_PRESETS_CPP})
# Its own unit in a unity build: it defines the same detail::EmbeddedPreset struct as presets.cpp.
set_source_files_properties(${FINERL_PRESETS_CPP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
