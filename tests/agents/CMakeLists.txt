# Properties every registered agent must have (LibTorch: all agents in one binary). The export test compiles
# generated policy headers with the system compiler (tests/policy/header_check.hpp).
finerl_test(NAME test_agents SOURCES test_agent_state.cpp test_policy_export.cpp
            DEPS finerl_algo finerl_env finerl_policy_torchscript TIMEOUT 900 UNITY)
target_compile_definitions(test_agents PRIVATE FINERL_CXX="${CMAKE_CXX_COMPILER}"
                           FINERL_HEADER_DRIVER="${PROJECT_SOURCE_DIR}/tests/policy/header_driver.cpp")
