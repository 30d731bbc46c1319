# The harness: the runner pieces (a library), the `velobench` subcommands (cli/) and the kernel
# benchmarks (benchmarks/, Google Benchmark).

# The commit and dirty flag, refreshed at every build (cmake/BuildStamp.cmake).
set(VELOBENCH_STAMP ${CMAKE_CURRENT_BINARY_DIR}/generated/harness/BuildStamp.h)
add_custom_target(velobench_build_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VELOBENCH_STAMP} -P ${PROJECT_SOURCE_DIR}/cmake/BuildStamp.cmake
  BYPRODUCTS ${VELOBENCH_STAMP}
  COMMENT "Recording the commit"
  VERBATIM)

add_library(velobench_harness
  CellResult.cpp
  Checksum.cpp
  Clock.cpp
  Counters.cpp
  DataPath.cpp
  EventFeed.cpp
  EventSource.cpp
  FrequencyProbe.cpp
  GbenchJson.cpp
  ProcessGroup.cpp
  ResultsFile.cpp
  RunContext.cpp
  Statistics.cpp
  TemporaryFolder.cpp
  ThroughputRun.cpp
)
add_library(velobench::harness ALIAS velobench_harness)
add_dependencies(velobench_harness velobench_build_stamp)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
target_compile_definitions(velobench_harness PRIVATE
  VELOBENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  VELOBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  VELOBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
target_include_directories(velobench_harness PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(velobench_harness PUBLIC nlohmann_json::nlohmann_json PRIVATE TBB::tbb Threads::Threads PkgConfig::PAPI)
velobench_layer(velobench_harness harness DEPENDS reco validation topology kernels events)

# The options of a cell (run, validate, and the matrix's runs), shared with fuzz/OptionsFuzz.cpp.
add_library(velobench_cli_options cli/PipelineOptions.cpp cli/RunOptions.cpp)
add_library(velobench::cli_options ALIAS velobench_cli_options)
target_link_libraries(velobench_cli_options PUBLIC velobench::harness CLI11::CLI11)

add_executable(velobench
  cli/main.cpp
  cli/ImportCommand.cpp
  cli/InfoCommand.cpp
  cli/ValidateCommand.cpp
  cli/RunCommand.cpp
  cli/MatrixCommand.cpp
  cli/KernelsCommand.cpp
  cli/KernelsRun.cpp
  cli/ChildProcess.cpp
  cli/ProbeCommand.cpp
  cli/ReportCommand.cpp
  cli/TopologyCommand.cpp
  cli/ParametersCommand.cpp
)
target_link_libraries(velobench PRIVATE velobench::cli_options)
target_compile_definitions(velobench PRIVATE VELOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Kernels alone, with their peers (Google Benchmark); the Highway peer uses Highway's own
# dynamic dispatch.
add_executable(velobench-kernels benchmarks/KernelsBenchmark.cpp benchmarks/HwyCompress.cpp)
target_include_directories(velobench-kernels PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench-kernels PRIVATE velobench::harness benchmark::benchmark PkgConfig::HWY Threads::Threads)
