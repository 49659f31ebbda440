# The finerl CLI: every apps/finerl/cmd_*.cpp registers one subcommand (see commands.hpp).
# run_setup.cpp (a run from its Config: envs, agent, trainer options, run folder) is a library of its own,
# shared with the Python bindings (python/), so that both build runs by one set of rules.
add_library(finerl_run_setup STATIC run_setup.cpp)
target_include_directories(finerl_run_setup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finerl_run_setup PUBLIC finerl_train finerl_algo finerl_nn)
finerl_warnings(finerl_run_setup)

file(GLOB FINERL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FINERL_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/run_setup.cpp)
add_executable(finerl ${FINERL_APP_SOURCES})
target_link_libraries(finerl PRIVATE finerl_run_setup finerl_policy_torchscript CLI11::CLI11 fmt::fmt)
finerl_warnings(finerl)
install(TARGETS finerl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
