# Machine discovery, placement plans and thread binding (hwloc).
add_library(velobench_topology Topology.cpp Placement.cpp Binding.cpp TopologyReport.cpp)
add_library(velobench::topology ALIAS velobench_topology)
target_include_directories(velobench_topology PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(velobench_topology PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::HWLOC)
velobench_layer(velobench_topology topology DEPENDS events)
