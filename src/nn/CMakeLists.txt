# nn/ holds both network engines. finerl_dense is torch-free (the flat-buffer MLP engine: forward, backward,
# Adam over one buffer; BLAS only); finerl_nn is the only layer (with algo/) that includes LibTorch.
# Explicit source lists (no GLOB).
set(D ${CMAKE_CURRENT_SOURCE_DIR})
finerl_library(finerl_dense ALIAS dense
  SOURCES ${D}/activation.cpp ${D}/dense_mlp.cpp
  DEPS finerl_core BLAS::BLAS Eigen3::Eigen)
finerl_library(finerl_nn ALIAS nn
  SOURCES ${D}/allocator.cpp ${D}/cpu_kernels.cpp ${D}/distributions.cpp ${D}/flat_params.cpp ${D}/io.cpp
          ${D}/mlp.cpp ${D}/optim.cpp ${D}/state_fields.cpp ${D}/threads.cpp
  DEPS finerl_core finerl_dense ${TORCH_LIBRARIES} UNITY)
