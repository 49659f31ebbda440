# The only layer (with algo/) that includes LibTorch.
file(GLOB FINERL_NN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
finerl_library(finerl_nn ALIAS nn SOURCES ${FINERL_NN_SOURCES} DEPS finerl_core ${TORCH_LIBRARIES})
