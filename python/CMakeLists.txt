# The Python module `finerl` (docs/python.md): a pybind11 extension `finerl._finerl` plus the pure-Python
# package around it (python/finerl). The build tree holds an importable package in ${FINERL_PYTHON_DIR}
# (PYTHONPATH=build/python); `cmake --install` puts it into the Python site directory of the prefix.
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "finerl: pybind11 not found (apt-get install pybind11-dev python3-dev): no Python module")
  return()
endif()

set(FINERL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(_finerl MODULE NO_EXTRAS  # NO_EXTRAS: no LTO (minutes of linking for nothing measurable)
    src/module.cpp src/bind_env.cpp src/bind_vec_env.cpp src/bind_agent.cpp src/py_env.cpp)
target_link_libraries(_finerl PRIVATE finerl_run_setup finerl_env)
target_include_directories(_finerl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
finerl_warnings(_finerl)
set_target_properties(_finerl PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FINERL_PYTHON_DIR}/finerl)

# The package's Python files, copied next to the extension at every build (edits show up without re-running
# cmake).
file(GLOB FINERL_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/finerl/*.py)
add_custom_target(finerl_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FINERL_PYTHON_DIR}/finerl
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${FINERL_PY_FILES} ${FINERL_PYTHON_DIR}/finerl/
  SOURCES ${FINERL_PY_FILES})
add_dependencies(_finerl finerl_python_files)

# Site directory relative to the prefix: Debian's interpreter reads <prefix>/lib/python3.X/dist-packages
# (e.g. /usr/local/lib/python3.11/dist-packages), others <prefix>/lib/python3.X/site-packages.
if(NOT FINERL_PYTHON_INSTALL_DIR)
  set(_site site-packages)
  if(Python_SITEARCH MATCHES "dist-packages" OR PYTHON_SITE_PACKAGES MATCHES "dist-packages"
     OR EXISTS /etc/debian_version)
    set(_site dist-packages)
  endif()
  set(FINERL_PYTHON_INSTALL_DIR
      ${CMAKE_INSTALL_LIBDIR}/python${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}/${_site})
endif()
install(TARGETS _finerl LIBRARY DESTINATION ${FINERL_PYTHON_INSTALL_DIR}/finerl)
install(FILES ${FINERL_PY_FILES} DESTINATION ${FINERL_PYTHON_INSTALL_DIR}/finerl)

if(FINERL_BUILD_TESTS)
  find_program(FINERL_PYTEST_FOUND NAMES pytest-3 pytest)
  execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE _pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(_pytest_missing)
    message(STATUS "finerl: python3-pytest or python3-numpy missing: the Python tests are not registered")
  else()
    # One process for every Python test file (LibTorch costs 0.5 s to load per process).
    add_test(NAME test_python
             COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(test_python PROPERTIES
      ENVIRONMENT "PYTHONPATH=${FINERL_PYTHON_DIR};FINERL_CLI=$<TARGET_FILE:finerl>;PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endif()
endif()
