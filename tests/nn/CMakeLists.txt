finerl_test(NAME test_nn SOURCES test_nn.cpp test_state_fields.cpp test_dense_mlp.cpp DEPS finerl_nn UNITY)
