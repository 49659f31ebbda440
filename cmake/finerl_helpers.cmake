# finerl_library(NAME <target> SOURCES ... DEPS ...): a static library of one layer, exported as finerl::<alias>.
set(FINERL_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
function(finerl_warnings target)
  target_compile_options(${target} PRIVATE ${FINERL_WARNINGS})
  if(FINERL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(finerl_library name)
  cmake_parse_arguments(A "" "ALIAS" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(NOT A_SOURCES)
    set(A_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)  # layer with no sources yet
  endif()
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  finerl_warnings(${name})
  if(A_ALIAS)
    set_target_properties(${name} PROPERTIES EXPORT_NAME ${A_ALIAS})
    add_library(finerl::${A_ALIAS} ALIAS ${name})
  endif()
  install(TARGETS ${name} EXPORT finerlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# finerl_test(NAME <bin> SOURCES ... DEPS ...): one gtest binary = one ctest entry (LibTorch processes cost 0.5 s
# to start, so torch tests are grouped into few binaries rather than one process per test case).
function(finerl_test name)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  finerl_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${A_TIMEOUT} ENVIRONMENT "FINERL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(A_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}")
  endif()
endfunction()
