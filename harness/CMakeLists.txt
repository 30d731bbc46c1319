add_executable(velobench
  main.cpp
  Clock.cpp
  PipelineOptions.cpp
  ImportCommand.cpp
  InfoCommand.cpp
  ValidateCommand.cpp
  RunCommand.cpp
  TopologyCommand.cpp
)
target_compile_definitions(velobench PRIVATE VELOBENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(velobench PRIVATE velobench_kernels velobench_events velobench_topology CLI11::CLI11 TBB::tbb Threads::Threads)
