add_library(velobench_topology Topology.cpp)
target_include_directories(velobench_topology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench_topology PUBLIC PkgConfig::HWLOC)
