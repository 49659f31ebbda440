finerl_test(NAME test_core SOURCES test_config.cpp test_rng.cpp test_archive.cpp DEPS finerl_core TIMEOUT 120)
