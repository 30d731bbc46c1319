# The harness: the runner pieces (a library), the `velobench` subcommands (cli/) and the kernel
# benchmarks (benchmarks/, Google Benchmark).
add_library(velobench_harness
  Clock.cpp
  DataPath.cpp
  EventSource.cpp
  Statistics.cpp
  ThroughputRun.cpp
)
add_library(velobench::harness ALIAS velobench_harness)
target_compile_definitions(velobench_harness PRIVATE VELOBENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(velobench_harness PUBLIC nlohmann_json::nlohmann_json PRIVATE TBB::tbb Threads::Threads)
velobench_layer(velobench_harness harness DEPENDS reco validation topology kernels events)

add_executable(velobench
  cli/main.cpp
  cli/PipelineOptions.cpp
  cli/ImportCommand.cpp
  cli/InfoCommand.cpp
  cli/ValidateCommand.cpp
  cli/RunCommand.cpp
  cli/TopologyCommand.cpp
  cli/ParametersCommand.cpp
)
target_link_libraries(velobench PRIVATE velobench::harness CLI11::CLI11)

# Kernels alone, with their peers (Google Benchmark); the Highway peer uses Highway's own
# dynamic dispatch.
add_executable(velobench-kernels benchmarks/KernelsBenchmark.cpp benchmarks/HwyCompress.cpp)
target_include_directories(velobench-kernels PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench-kernels PRIVATE velobench::harness benchmark::benchmark PkgConfig::HWY Threads::Threads)
