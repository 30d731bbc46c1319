#include "topology/Topology.h"

#include <hwloc.h>
#include <sys/utsname.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "events/Error.h"

namespace velobench {

namespace {

int ancestorIndex(hwloc_topology_t topo, hwloc_obj_t obj, hwloc_obj_type_t type) {
  hwloc_obj_t a = hwloc_get_ancestor_obj_by_type(topo, type, obj);
  return a ? static_cast<int>(a->logical_index) : -1;
}

std::string firstLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// The flags of /proc/cpuinfo that decide which backends and frequency classes run.
std::vector<std::string> simdFlags() {
  static const std::set<std::string> wanted = {"sse2",     "ssse3",     "sse4_1",     "sse4_2",      "popcnt",       "avx",
                                               "avx2",     "fma",       "bmi1",       "bmi2",        "avx512f",      "avx512cd",
                                               "avx512dq", "avx512bw",  "avx512vl",   "avx512vbmi",  "avx512vbmi2",  "avx512_vnni",
                                               "avx512_bf16", "avx512_fp16", "avx_vnni", "amx_tile", "constant_tsc", "nonstop_tsc"};
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream words(line.substr(line.find(':') + 1));
    std::vector<std::string> found;
    for (std::string w; words >> w;)
      if (wanted.count(w)) found.push_back(w);
    return found;
  }
  return {};
}

MachineTopology fromLoaded(hwloc_topology_t topo, std::string origin) {
  MachineTopology m;
  m.origin = std::move(origin);
  m.packages = std::max(1, hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_PACKAGE));
  m.numaNodes = std::max(1, hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_NUMANODE));
  m.dies = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_DIE);
  m.l3Domains = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_L3CACHE);
  m.cores = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_CORE);
  m.levelNames = {"package", "numa"};
  if (m.dies > 0) m.levelNames.push_back("die");
  if (m.l3Domains > 0) m.levelNames.push_back("l3");
  m.levelNames.insert(m.levelNames.end(), {"core", "pu"});
  if (hwloc_obj_t pkg = hwloc_get_obj_by_type(topo, HWLOC_OBJ_PACKAGE, 0)) {
    const auto info = [&](const char* key) -> std::string {
      const char* v = hwloc_obj_get_info_by_name(pkg, key);
      return v ? v : "";
    };
    m.cpuVendor = info("CPUVendor");
    m.cpuModel = info("CPUModel");
    if (!info("CPUFamilyNumber").empty()) m.cpuFamily = std::stoi(info("CPUFamilyNumber"));
    if (!info("CPUModelNumber").empty()) m.cpuModelNumber = std::stoi(info("CPUModelNumber"));
  }
  for (int c = 0; c < m.cores; ++c) {
    hwloc_obj_t core = hwloc_get_obj_by_type(topo, HWLOC_OBJ_CORE, static_cast<unsigned>(c));
    ProcessingUnit pu;
    pu.core = c;
    pu.l3 = ancestorIndex(topo, core, HWLOC_OBJ_L3CACHE);
    pu.die = ancestorIndex(topo, core, HWLOC_OBJ_DIE);
    pu.package = std::max(0, ancestorIndex(topo, core, HWLOC_OBJ_PACKAGE));
    // The NUMA node is a memory child of an ancestor (hwloc 2): the nearest one with memory.
    pu.numa = 0;
    for (hwloc_obj_t a = core; a; a = a->parent)
      if (a->memory_arity > 0) {
        pu.numa = static_cast<int>(a->memory_first_child->logical_index);
        break;
      }
    int rank = 0;
    unsigned os;
    hwloc_bitmap_foreach_begin(os, core->cpuset) {
      pu.os = static_cast<int>(os);
      pu.smtRank = rank++;
      m.pus.push_back(pu);
    }
    hwloc_bitmap_foreach_end();
  }
  return m;
}

struct LoadedTopology {
  hwloc_topology_t topo = nullptr;
  LoadedTopology() { hwloc_topology_init(&topo); }
  ~LoadedTopology() { hwloc_topology_destroy(topo); }
};

}  // namespace

MachineTopology MachineTopology::discover() {
  LoadedTopology t;
  if (hwloc_topology_load(t.topo) != 0) throw std::runtime_error("hwloc could not load this machine's topology");
  MachineTopology m = fromLoaded(t.topo, "this machine");
  m.isThisMachine = true;
  m.isaFeatures = simdFlags();
  m.isolatedCpus = firstLine("/sys/devices/system/cpu/isolated");
  m.smt = firstLine("/sys/devices/system/cpu/smt/control");
  utsname u{};
  if (uname(&u) == 0) m.kernelRelease = std::string(u.sysname) + " " + u.release;
  return m;
}

MachineTopology MachineTopology::fromXml(const std::string& path) {
  LoadedTopology t;
  if (hwloc_topology_set_xml(t.topo, path.c_str()) != 0 || hwloc_topology_load(t.topo) != 0)
    throwInputError(path, "not an hwloc XML topology (make one with: lstopo --of xml FILE)");
  return fromLoaded(t.topo, "xml " + path);
}

MachineTopology MachineTopology::fromSynthetic(const std::string& description) {
  LoadedTopology t;
  if (hwloc_topology_set_synthetic(t.topo, description.c_str()) != 0 || hwloc_topology_load(t.topo) != 0)
    throwInputError("--synthetic", "'" + description + "' is not an hwloc synthetic description (e.g. \"pack:2 [numa] l3:1 core:16 pu:2\")");
  return fromLoaded(t.topo, "synthetic " + description);
}

int MachineTopology::threadsPerCore() const { return cores > 0 ? static_cast<int>(pus.size()) / cores : 1; }

std::string MachineTopology::summary() const {
  std::ostringstream s;
  const auto plural = [&](int n, const char* what) { s << n << " " << what << (n == 1 ? "" : "s"); };
  plural(packages, "package");
  s << ", ";
  plural(numaNodes, "NUMA node");
  s << ", ";
  plural(dies, "die");
  s << ", ";
  plural(l3Domains, "L3 domain");
  s << ", ";
  plural(cores, "core");
  s << ", ";
  plural(static_cast<int>(pus.size()), "hardware thread");
  return s.str();
}

}  // namespace velobench
