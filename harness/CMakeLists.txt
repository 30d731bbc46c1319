add_executable(velobench
  main.cpp
  Clock.cpp
  PipelineOptions.cpp
  ImportCommand.cpp
  InfoCommand.cpp
  ValidateCommand.cpp
  RunCommand.cpp
  TopologyCommand.cpp
  DataPath.cpp
)
target_compile_definitions(velobench PRIVATE VELOBENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(velobench PRIVATE velobench_kernels velobench_events velobench_topology CLI11::CLI11 TBB::tbb Threads::Threads)

# Kernels alone, with their peers (Google Benchmark). The Highway peer is built for AVX-512 in
# its own translation unit and only run where the CPU has it.
add_executable(velobench-kernels KernelsBenchmark.cpp HwyCompress.cpp DataPath.cpp)
set_source_files_properties(HwyCompress.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512vl;-mavx512bw;-mavx512dq;-mfma;-Wno-maybe-uninitialized")
target_compile_definitions(velobench-kernels PRIVATE VELOBENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(velobench-kernels PRIVATE velobench_kernels velobench_events benchmark::benchmark PkgConfig::HWY Threads::Threads)
