#pragma once
// What every results file records besides its cells: the machine (CPU, topology, kernel,
// measured frequencies, counter availability and sources, oneTBB and tbbbind), the build
// (compiler, flags, flags per backend, commit, dirty flag, binary checksum) and the input
// (file, checksum, events, GEC).
#include <nlohmann/json.hpp>
#include <string>

#include "harness/Counters.h"
#include "harness/EventSource.h"
#include "reco/Gec.h"
#include "topology/Topology.h"

namespace velobench {

nlohmann::json buildJson();
// `frequencies`: a probeFrequencies() result.
nlohmann::json machineJson(const MachineTopology& machine, const CounterPlan& counters, const nlohmann::json& frequencies);
nlohmann::json inputJson(const std::string& path, const EventSource& source, const GecConfig& gec);
// oneTBB's version and whether tbbbind (its hwloc-based NUMA support) was found: without it
// oneTBB reports one NUMA node of index -1, and the harness places with hwloc either way.
nlohmann::json tbbJson();
std::string selfExecutable();  // /proc/self/exe, resolved

}  // namespace velobench
