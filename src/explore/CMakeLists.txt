# Action processes and their sequence densities; no networks (plain C++ + Eigen).
file(GLOB FINERL_EXPLORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
finerl_library(finerl_explore ALIAS explore SOURCES ${FINERL_EXPLORE_SOURCES} DEPS finerl_core Eigen3::Eigen)
