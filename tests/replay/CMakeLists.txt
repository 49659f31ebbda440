finerl_test(test_replay SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_replay.cpp DEPS finerl_replay)
