# ACER-family agents (LibTorch): one binary.
finerl_test(NAME test_acer SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_acer.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/test_acer_math.cpp DEPS finerl_algo_acer finerl_env
            TIMEOUT 1200 UNITY)
