#include "topology/Topology.h"

#include <hwloc.h>

#include <map>
#include <sstream>
#include <stdexcept>

namespace velobench {

namespace {
int ancestorIndex(hwloc_topology_t topo, hwloc_obj_t obj, hwloc_obj_type_t type) {
  hwloc_obj_t a = hwloc_get_ancestor_obj_by_type(topo, type, obj);
  return a ? static_cast<int>(a->logical_index) : -1;
}
}  // namespace

MachineTopology MachineTopology::discover() {
  hwloc_topology_t topo;
  if (hwloc_topology_init(&topo) != 0 || hwloc_topology_load(topo) != 0) throw std::runtime_error("hwloc could not load the topology");
  MachineTopology m;
  m.packages = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_PACKAGE);
  m.numaNodes = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_NUMANODE);
  m.l3Domains = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_L3CACHE);
  if (hwloc_obj_t pkg = hwloc_get_obj_by_type(topo, HWLOC_OBJ_PACKAGE, 0))
    if (const char* model = hwloc_obj_get_info_by_name(pkg, "CPUModel")) m.cpuModel = model;
  const int nCores = hwloc_get_nbobjs_by_type(topo, HWLOC_OBJ_CORE);
  for (int c = 0; c < nCores; ++c) {
    hwloc_obj_t core = hwloc_get_obj_by_type(topo, HWLOC_OBJ_CORE, static_cast<unsigned>(c));
    CoreInfo info;
    info.index = c;
    info.l3 = ancestorIndex(topo, core, HWLOC_OBJ_L3CACHE);
    info.package = ancestorIndex(topo, core, HWLOC_OBJ_PACKAGE);
    hwloc_obj_t numa = nullptr;
    for (hwloc_obj_t a = core; a && !numa; a = a->parent)
      if (a->memory_arity > 0) numa = a->memory_first_child;
    info.numa = numa ? static_cast<int>(numa->logical_index) : 0;
    unsigned pu;
    hwloc_bitmap_foreach_begin(pu, core->cpuset) info.pus.push_back(static_cast<int>(pu));
    hwloc_bitmap_foreach_end();
    m.cores.push_back(info);
  }
  hwloc_topology_destroy(topo);
  return m;
}

std::string MachineTopology::render() const {
  std::ostringstream out;
  out << "Machine: " << (cpuModel.empty() ? "unknown CPU" : cpuModel) << "\n";
  out << "  " << packages << " package(s), " << numaNodes << " NUMA node(s), " << l3Domains << " L3 domain(s), " << cores.size()
      << " core(s)\n";
  std::map<std::tuple<int, int, int>, std::vector<const CoreInfo*>> groups;
  for (const auto& c : cores) groups[{c.package, c.numa, c.l3}].push_back(&c);
  for (const auto& [key, list] : groups) {
    const auto [pkg, numa, l3] = key;
    out << "  Package " << pkg << "  NUMA " << numa << "  L3 " << l3 << " :";
    for (const auto* c : list) {
      out << "  [core " << c->index << ": PU";
      for (int p : c->pus) out << " " << p;
      out << "]";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace velobench
