# Per-backend target flags. Each backend's translation unit is compiled with its own flags so
# one binary holds all six; the dispatch (simd/Dispatch.cpp) picks one at run time.
if(VELOBENCH_SCALAR_AUTOVEC)
  set(VELOBENCH_FLAGS_SCALAR "")
  set(VELOBENCH_SCALAR_AUTOVEC_ON 1)
else()
  set(VELOBENCH_FLAGS_SCALAR "-fno-tree-vectorize -fno-tree-slp-vectorize")
  set(VELOBENCH_SCALAR_AUTOVEC_ON 0)
endif()
set(VELOBENCH_FLAGS_SSE "-msse4.2 -mpopcnt")
set(VELOBENCH_FLAGS_AVX2 "-mavx2 -mfma -mbmi -mbmi2 -mpopcnt")
set(VELOBENCH_FLAGS_AVX512 "-mavx512f -mavx512vl -mavx512bw -mavx512dq -mfma -mbmi -mbmi2 -mpopcnt -mprefer-vector-width=512")
set(VELOBENCH_FLAGS_AVX256 "-mavx512f -mavx512vl -mavx512bw -mavx512dq -mfma -mbmi -mbmi2 -mpopcnt -mprefer-vector-width=256")
set(VELOBENCH_FLAGS_AVX128 "-mavx512f -mavx512vl -mavx512bw -mavx512dq -mfma -mbmi -mbmi2 -mpopcnt -mprefer-vector-width=128")
configure_file(simd/BackendFlags.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/kernels/simd/BackendFlags.h @ONLY)

foreach(b Scalar Sse Avx2 Avx512 Avx256 Avx128)
  string(TOUPPER ${b} B)
  separate_arguments(flags UNIX_COMMAND "${VELOBENCH_FLAGS_${B}}")
  # GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own undefined-register idiom.
  list(APPEND flags -Wno-maybe-uninitialized)
  set_source_files_properties(backends/${b}.cpp PROPERTIES COMPILE_OPTIONS "${flags}")
endforeach()

add_library(velobench_kernels
  simd/Dispatch.cpp
  BackendImpl.cpp
  Containers.cpp
  SpTables.cpp
  pipeline/Clustering.cpp
  pipeline/Fit.cpp
  pipeline/Gec.cpp
  pipeline/Pipeline.cpp
  pipeline/OverlapSeeding.cpp
  pipeline/SharedHitSeeding.cpp
  pipeline/TrackMerging.cpp
  backends/Scalar.cpp
  backends/Sse.cpp
  backends/Avx2.cpp
  backends/Avx512.cpp
  backends/Avx256.cpp
  backends/Avx128.cpp
)
target_include_directories(velobench_kernels PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(velobench_kernels PUBLIC velobench_events)
