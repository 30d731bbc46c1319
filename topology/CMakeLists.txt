# Machine discovery (hwloc).
add_library(velobench_topology Topology.cpp)
add_library(velobench::topology ALIAS velobench_topology)
target_include_directories(velobench_topology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench_topology PRIVATE PkgConfig::HWLOC)
velobench_layer(velobench_topology topology)
