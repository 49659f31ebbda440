# The real-time control-loop example (docs/deploy.md): an exported policy header driving a MuJoCo task on a
# dedicated thread at its control rate. The header is exported at build time from FINERL_CONTROL_LOOP_RUN, or,
# when that is empty, from a tiny HalfCheetah run at d = 10 (200 Hz) trained on the spot (a few hundred steps,
# no update: the loop's timing does not depend on how well the policy runs).
set(FINERL_CONTROL_LOOP_RUN "" CACHE PATH
    "Run folder whose policy the control-loop example runs (empty: a tiny HalfCheetah run trained at build time)")
set(dir ${CMAKE_CURRENT_BINARY_DIR}/policy)
set(header ${dir}/finerl_policy.hpp)
if(FINERL_CONTROL_LOOP_RUN)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND finerl export --run ${FINERL_CONTROL_LOOP_RUN} --format header --out ${header}
    DEPENDS finerl
    COMMENT "Exporting the policy of ${FINERL_CONTROL_LOOP_RUN} for the control-loop example")
else()
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND finerl train --algo acerac --env HalfCheetah --time-divisor 10 --steps 300 --seed 0 --out ${dir}/run
            --force --set acerac.actor_hidden=[64,64] --set acerac.critic_hidden=[64,64]
            --set acerac.memory_size=1000 --set train.evaluate=false --set train.progress=none
    COMMAND finerl export --run ${dir}/run --checkpoint latest --format header --out ${header}
    DEPENDS finerl
    COMMENT "Exporting the control-loop example's policy (a tiny HalfCheetah run at d = 10)")
endif()
add_executable(control_loop control_loop.cpp ${header})
target_compile_definitions(control_loop PRIVATE FINERL_POLICY_HEADER="${header}")
target_link_libraries(control_loop PRIVATE finerl_env Threads::Threads)
finerl_warnings(control_loop)

if(FINERL_BUILD_TESTS)
  # 3 s at 100 Hz: no tick may take more CPU time than the period, and misses (the machine's: a preempted or
  # late-woken thread) stay under 5 % of the ticks; FINERL_RT_STRICT=1 allows none (docs/deploy.md).
  add_test(NAME control_loop_realtime COMMAND control_loop --seconds 3 --rate 100 --check)
  set_tests_properties(control_loop_realtime PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
endif()
