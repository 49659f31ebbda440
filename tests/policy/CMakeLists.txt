# The policy writers (torch-free): generated headers are compiled at test time with the system compiler.
finerl_test(NAME test_policy SOURCES test_policy.cpp DEPS finerl_policy nlohmann_json::nlohmann_json
            TIMEOUT 300)
target_compile_definitions(test_policy PRIVATE FINERL_CXX="${CMAKE_CXX_COMPILER}"
                           FINERL_HEADER_DRIVER="${CMAKE_CURRENT_SOURCE_DIR}/header_driver.cpp")
