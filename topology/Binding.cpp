#include "topology/Binding.h"

#include <hwloc.h>
#include <sched.h>

#include <stdexcept>
#include <string>

#include "events/Error.h"

namespace velobench {

namespace {
hwloc_topology_t thisMachine() {
  static hwloc_topology_t topo = [] {
    hwloc_topology_t t;
    if (hwloc_topology_init(&t) != 0 || hwloc_topology_load(t) != 0) throw std::runtime_error("hwloc could not load this machine's topology");
    return t;
  }();
  return topo;
}

struct Bitmap {
  hwloc_bitmap_t set = hwloc_bitmap_alloc();
  ~Bitmap() { hwloc_bitmap_free(set); }
};
}  // namespace

void bindThisThread(const std::vector<int>& cpus) {
  Bitmap b;
  if (cpus.empty()) {
    hwloc_bitmap_copy(b.set, hwloc_topology_get_complete_cpuset(thisMachine()));
  } else {
    for (int c : cpus) hwloc_bitmap_set(b.set, static_cast<unsigned>(c));
  }
  if (hwloc_set_cpubind(thisMachine(), b.set, HWLOC_CPUBIND_THREAD | HWLOC_CPUBIND_STRICT) != 0 &&
      hwloc_set_cpubind(thisMachine(), b.set, HWLOC_CPUBIND_THREAD) != 0) {
    char* text = nullptr;
    hwloc_bitmap_list_asprintf(&text, b.set);
    const std::string list = text ? text : "?";
    free(text);
    throwInputError("--bind", "the kernel refused to bind a thread to PUs " + list + " (outside this process's allowed CPUs? taskset or cgroups)");
  }
}

std::vector<int> thisThreadBinding() {
  Bitmap b;
  std::vector<int> out;
  if (hwloc_get_cpubind(thisMachine(), b.set, HWLOC_CPUBIND_THREAD) != 0) return out;
  unsigned c;
  hwloc_bitmap_foreach_begin(c, b.set) out.push_back(static_cast<int>(c));
  hwloc_bitmap_foreach_end();
  return out;
}

int currentCpu() { return sched_getcpu(); }

}  // namespace velobench
