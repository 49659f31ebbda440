# libFuzzer targets (docs/testing.md, "Fuzzing"): built only by the fuzz build (-DFINERL_FUZZ=ON, clang),
# which compiles every finerl library it links with -fsanitize=fuzzer-no-link,address,undefined; the targets
# link libFuzzer's main. `make fuzz` runs each on tests/fuzz/corpus/<name>; ctest replays each corpus once.
if(NOT FINERL_FUZZ)
  return()
endif()

set(FINERL_FUZZ_DEPS_config finerl_core finerl_env finerl_train finerl_agent_reference finerl_hrl_core)
set(FINERL_FUZZ_DEPS_set finerl_core)
set(FINERL_FUZZ_DEPS_plan finerl_core finerl_train)
set(FINERL_FUZZ_DEPS_checkpoint finerl_core finerl_replay finerl_hrl_core finerl_train finerl_agent_reference)
set(FINERL_FUZZ_DEPS_metrics finerl_core finerl_train)

set(FINERL_FUZZ_TARGETS)
foreach(name config set plan checkpoint metrics)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${FINERL_FUZZ_DEPS_${name}})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  finerl_warnings(fuzz_${name})
  list(APPEND FINERL_FUZZ_TARGETS fuzz_${name})
  # Every corpus input once (-runs=0): the regression inputs of fixed bugs stay fixed.
  add_test(NAME fuzz_${name}_corpus COMMAND fuzz_${name} -runs=0 -rss_limit_mb=2048 -malloc_limit_mb=2048
                                            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endforeach()

# Writes the generated seeds (checkpoints, metrics.csv of a short run) into a corpus directory.
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE finerl_core finerl_replay finerl_hrl_core finerl_train
                                              finerl_agent_reference)
finerl_warnings(make_fuzz_seeds)

add_custom_target(fuzz_targets DEPENDS ${FINERL_FUZZ_TARGETS} make_fuzz_seeds)
