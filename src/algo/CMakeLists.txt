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
  DEPS finerl_nn finerl_replay finerl_explore finerl_env)
finerl_library(finerl_algo ALIAS algo SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/registry.cpp
  DEPS finerl_agent_reference finerl_algo_acer finerl_algo_baselines)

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
