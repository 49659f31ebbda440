# The finerl CLI: every apps/finerl/cmd_*.cpp registers one subcommand (see commands.hpp).
file(GLOB FINERL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(finerl ${FINERL_APP_SOURCES})
target_link_libraries(finerl PRIVATE finerl_train finerl_algo finerl_nn CLI11::CLI11 fmt::fmt)
finerl_warnings(finerl)
install(TARGETS finerl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
