find_package(GTest REQUIRED)
# One folder per area, each with its own CMakeLists.txt (finerl_test(...) calls).
file(GLOB FINERL_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${FINERL_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
