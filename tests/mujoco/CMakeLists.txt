# MuJoCo robot tasks, rendering and video output (torch-free).
finerl_test(NAME test_mujoco SOURCES test_tasks.cpp test_physics.cpp test_render.cpp DEPS finerl_env TIMEOUT 300)
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_compile_definitions(test_mujoco PRIVATE FINERL_HAVE_ZLIB)
  target_link_libraries(test_mujoco PRIVATE ${ZLIB_LIBRARIES})
endif()
# `finerl render` end to end (needs the CLI binary; a few seconds).
if(TARGET finerl)
  add_test(NAME render_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh $<TARGET_FILE:finerl>)
  set_tests_properties(render_cli PROPERTIES TIMEOUT 120)
endif()
