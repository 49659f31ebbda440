# The only layer (with algo/) that includes LibTorch. Explicit source list (no GLOB).
set(D ${CMAKE_CURRENT_SOURCE_DIR})
finerl_library(finerl_nn ALIAS nn
  SOURCES ${D}/allocator.cpp ${D}/cpu_kernels.cpp ${D}/distributions.cpp ${D}/io.cpp ${D}/mlp.cpp ${D}/optim.cpp
          ${D}/state_fields.cpp ${D}/threads.cpp
  DEPS finerl_core ${TORCH_LIBRARIES})
