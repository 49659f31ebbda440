# Env layer: API, wrappers, registry, classic control, MuJoCo tasks (embedded MJCF) and offscreen rendering.
file(GLOB FINERL_ENV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/classic/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/*.cpp)
finerl_library(finerl_env ALIAS env SOURCES ${FINERL_ENV_SOURCES} DEPS finerl_core mujoco::mujoco)
