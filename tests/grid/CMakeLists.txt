# Grid / report / smoothness / Slurm-backend tests. Torch-free: the sources under test are compiled in directly, so
# this binary neither links LibTorch nor waits for the rest of the train layer. CLI-level tests run the built
# `finerl`.
file(GLOB FINERL_GRID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB FINERL_GRID_UNDER_TEST CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/train/smoothness*.cpp
     ${PROJECT_SOURCE_DIR}/src/train/grid*.cpp ${PROJECT_SOURCE_DIR}/src/train/report*.cpp
     ${PROJECT_SOURCE_DIR}/src/train/plan*.cpp ${PROJECT_SOURCE_DIR}/apps/finerl/slurm*.cpp)
finerl_test(test_grid SOURCES ${FINERL_GRID_TEST_SOURCES} ${FINERL_GRID_UNDER_TEST}
  DEPS finerl_core yaml-cpp nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_include_directories(test_grid PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/apps/finerl)
target_compile_definitions(test_grid PRIVATE FINERL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# CLI tests run the real binary: build it first.
target_compile_definitions(test_grid PRIVATE FINERL_EXE="$<TARGET_FILE:finerl>")
add_dependencies(test_grid finerl)

# A real single-node Slurm (slurmctld + slurmd + munged from Debian's slurm-wlm and munge) runs a plan through
# --backend slurm, cancels a cell and resubmits it (docs/cluster.md, "Testing"). Exit 77 = skipped: only where the
# daemons cannot be started (not root, or the packages missing); where they can, any failure fails.
add_test(NAME slurm_grid COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/slurm-test.sh $<TARGET_FILE:finerl>
                                 ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_grid PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
