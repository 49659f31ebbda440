# Google Benchmarks: one binary per area (bench_<area>.cpp). Not run by ctest; see docs/benchmarks.md.
file(GLOB FINERL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${FINERL_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name STREQUAL "bench_replay")  # torch-free: links only its own layer, so it builds without LibTorch
    target_link_libraries(${name} PRIVATE finerl_replay benchmark::benchmark)
  elseif(name STREQUAL "bench_env")  # torch-free too: the env layer only
    target_link_libraries(${name} PRIVATE finerl_env benchmark::benchmark)
  else()
    target_link_libraries(${name} PRIVATE finerl_train finerl_algo finerl_nn benchmark::benchmark)
  endif()
endforeach()

# profile_ops: ATen op counts, GEMM shapes and FLOP-bound time of one update or acting step, and a perf loop
# (docs/benchmarks-profile.md). A plain program, not a Google Benchmark.
add_executable(profile_ops ${CMAKE_CURRENT_SOURCE_DIR}/profile_ops.cpp)
target_link_libraries(profile_ops PRIVATE finerl_train finerl_algo finerl_nn)
finerl_warnings(profile_ops)

# policy_header_latency: forward() latency of exported policy headers (docs/deploy.md), compiled with the
# system compiler at run time. Torch-free. A plain program, not a Google Benchmark.
add_executable(policy_header_latency ${CMAKE_CURRENT_SOURCE_DIR}/policy_header_latency.cpp)
target_link_libraries(policy_header_latency PRIVATE finerl_policy)
target_compile_definitions(policy_header_latency PRIVATE FINERL_CXX="${CMAKE_CXX_COMPILER}"
                           FINERL_HEADER_DRIVER="${PROJECT_SOURCE_DIR}/tests/policy/header_driver.cpp")
finerl_warnings(policy_header_latency)
