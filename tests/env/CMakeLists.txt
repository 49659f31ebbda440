finerl_test(NAME test_env SOURCES test_pendulum.cpp test_wrappers.cpp test_registry.cpp test_goal.cpp test_goal_platforms.cpp test_goal_mujoco.cpp test_goal_view.cpp DEPS finerl_env TIMEOUT 120)
