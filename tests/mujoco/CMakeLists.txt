# MuJoCo robot tasks, rendering and video output (torch-free).
finerl_test(NAME test_mujoco SOURCES test_tasks.cpp test_physics.cpp test_render.cpp DEPS finerl_env TIMEOUT 300)
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_compile_definitions(test_mujoco PRIVATE FINERL_HAVE_ZLIB)
  target_link_libraries(test_mujoco PRIVATE ${ZLIB_LIBRARIES})
endif()
