# Env layer: API, wrappers, registry, classic control, MuJoCo tasks (embedded MJCF) and offscreen rendering.
finerl_library(finerl_env ALIAS env SOURCES
    registry.cpp vec_env.cpp video.cpp wrappers.cpp
    classic/pendulum.cpp classic/tasks.cpp
    goal/canvas.cpp goal/drawbridge.cpp goal/flat_goal_env.cpp goal/goal_task.cpp goal/pendulum_hac.cpp
    goal/pictures.cpp goal/platforms.cpp goal/tasks.cpp goal/ur5_model.cpp goal/ur5_reacher.cpp
    mujoco/ant.cpp mujoco/half_cheetah.cpp mujoco/hopper.cpp mujoco/models.cpp mujoco/mujoco_env.cpp
    mujoco/planar_walker.cpp mujoco/render.cpp mujoco/tasks.cpp mujoco/walker2d.cpp
  DEPS finerl_core mujoco::mujoco Threads::Threads)

# 2-D pictures of the goal tasks (Drawbridge, Platforms): Cairo, linked by absolute path like OSMesa below.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED cairo)
target_include_directories(finerl_env PRIVATE ${CAIRO_INCLUDE_DIRS})
find_library(CAIRO_LIB cairo REQUIRED)
target_link_libraries(finerl_env PRIVATE ${CAIRO_LIB})

# Box2D 2.4.1 (Debian libbox2d-dev) for Platforms. Its CMake config gives box2d::box2d; the installed
# finerlConfig.cmake finds it again (find_dependency) for find_package(finerl) consumers.
find_package(box2d 2.4 REQUIRED CONFIG)
target_link_libraries(finerl_env PRIVATE box2d::box2d)

# Offscreen rendering (MuJoCo resolves GL at run time; we create the OSMesa context) and PNG compression. Linked by
# absolute path so that find_package(finerl) consumers need no extra imported targets.
find_library(OSMESA_LIB OSMesa)
if(OSMESA_LIB)
  target_compile_definitions(finerl_env PRIVATE FINERL_HAVE_OSMESA)
  target_link_libraries(finerl_env PRIVATE ${OSMESA_LIB})
else()
  message(STATUS "OSMesa not found: MuJoCo envs will not render (install libosmesa6-dev)")
endif()
find_package(ZLIB QUIET)
if(ZLIB_FOUND)
  target_compile_definitions(finerl_env PRIVATE FINERL_HAVE_ZLIB)
  target_include_directories(finerl_env PRIVATE ${ZLIB_INCLUDE_DIRS})
  target_link_libraries(finerl_env PRIVATE ${ZLIB_LIBRARIES})
endif()
