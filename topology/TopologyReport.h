#pragma once
// The topology and a placement for a person (compact, like lstopo's console output: one line
// per L3 domain with its cores and PUs) and for the results file (JSON).
#include <nlohmann/json.hpp>
#include <string>

#include "topology/Placement.h"
#include "topology/Topology.h"

namespace velobench {

std::string renderTopology(const MachineTopology& m);
std::string renderPlacement(const Placement& p);
nlohmann::json toJson(const MachineTopology& m);
nlohmann::json toJson(const Placement& p);

}  // namespace velobench
