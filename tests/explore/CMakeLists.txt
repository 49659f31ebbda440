# Exploration processes and their densities (torch-free).
finerl_test(NAME test_explore SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_explore.cpp DEPS finerl_explore)
