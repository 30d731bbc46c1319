#pragma once
// The machine as plain data, discovered with hwloc: packages, NUMA nodes, dies, L3 domains
// (a CCX on AMD), cores and their hardware threads (PUs), the CPU's identity and ISA features,
// and the kernel's view (isolated CPUs, SMT). The same structure comes from this machine, from
// an hwloc XML export of another one, or from an hwloc synthetic description, so that placement
// can be planned (and tested) for machines that are not this one.
#include <string>
#include <vector>

namespace velobench {

// One hardware thread. Every index is hwloc's logical index of the enclosing object (-1 where
// the machine has no such level), `os` the operating system's CPU number.
struct ProcessingUnit {
  int os = 0;
  int core = 0, l3 = -1, die = -1, numa = 0, package = 0;
  int smtRank = 0;  // 0 for a core's first hardware thread, 1 for its second, ...
};

struct MachineTopology {
  std::string origin;  // "this machine", "xml FILE" or "synthetic DESC"
  bool isThisMachine = false;
  std::string cpuVendor, cpuModel;
  int cpuFamily = -1, cpuModelNumber = -1;
  std::vector<std::string> isaFeatures;  // the SIMD-relevant flags the kernel reports (this machine only)
  std::string isolatedCpus;              // /sys/devices/system/cpu/isolated, "" for none
  std::string smt;                       // /sys/devices/system/cpu/smt/control: on, off, notsupported, ...
  std::string kernelRelease;
  int packages = 0, numaNodes = 0, dies = 0, l3Domains = 0, cores = 0;
  std::vector<ProcessingUnit> pus;  // ordered by core, then hardware thread
  std::vector<std::string> levelNames;  // "package", "numa", "die", "l3", "core", "pu" as present

  static MachineTopology discover();
  static MachineTopology fromXml(const std::string& path);     // InputError if hwloc cannot read it
  static MachineTopology fromSynthetic(const std::string& description);

  int threadsPerCore() const;
  std::string summary() const;  // one line: "2 packages, 2 NUMA nodes, ... 64 PUs"
};

}  // namespace velobench
