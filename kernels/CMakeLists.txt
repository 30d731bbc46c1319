# The isolated kernels, compiled once per backend of simd/Targets.h, and the dispatch.
configure_file(simd/BackendFlags.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/kernels/simd/BackendFlags.h @ONLY)
velobench_backend_sources(kernel_backends kernels/backends/KernelSet-inl.h)

add_library(velobench_kernels
  simd/Dispatch.cpp
  KernelSet.cpp
  SpTables.cpp
  ${kernel_backends}
)
add_library(velobench::kernels ALIAS velobench_kernels)
target_include_directories(velobench_kernels PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
velobench_layer(velobench_kernels kernels DEPENDS events)
