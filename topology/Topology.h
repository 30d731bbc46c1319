#pragma once
// Machine discovery with hwloc: packages, NUMA nodes, L3 domains, cores and their hardware
// threads, as plain data for placement and for printing.
#include <string>
#include <vector>

namespace velobench {

struct CoreInfo {
  int index;                 // logical core index
  std::vector<int> pus;      // OS indices of its hardware threads
  int l3 = -1, numa = -1, package = -1;
};

struct MachineTopology {
  std::string cpuModel;
  int packages = 0, numaNodes = 0, l3Domains = 0;
  std::vector<CoreInfo> cores;
  static MachineTopology discover();
  std::string render() const;  // lstopo-like text, one line per L3 domain
};

}  // namespace velobench
