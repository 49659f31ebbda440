# CLI-level tests: bad input (clear message, exit code, nothing overwritten), resume after kill -9, determinism,
# and a find_package(finerl) consumer built against an installed tree.
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:finerl>)
set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 600)
add_test(NAME cli_install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set_tests_properties(cli_install_consumer PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# What eval, render, report and list print (help defaults, env descriptions, returns) and the outputs they refuse.
add_test(NAME cli_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_outputs.sh $<TARGET_FILE:finerl>)
set_tests_properties(cli_outputs PROPERTIES TIMEOUT 300)
# `make demo` output (stub cmake and finerl: no build, no training).
add_test(NAME make_demo_quiet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_make_demo.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(make_demo_quiet PROPERTIES TIMEOUT 120)
# finerl export: the three formats and its errors (the header compiled with the system compiler).
add_test(NAME cli_export COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_export.sh $<TARGET_FILE:finerl>
                                      ${CMAKE_CXX_COMPILER})
set_tests_properties(cli_export PROPERTIES TIMEOUT 300)
