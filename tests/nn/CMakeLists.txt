finerl_test(NAME test_nn SOURCES test_nn.cpp DEPS finerl_nn)
