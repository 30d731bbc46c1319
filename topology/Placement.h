#pragma once
// Placement plans: which process and which worker thread runs on which hardware threads, for a
// binding mode, a process count and a thread count per process, on any MachineTopology (this
// machine, an XML export or a synthetic one). Plain data; topology/Binding.h applies a plan.
//
//   none     workers unbound, every process on the whole machine
//   thread   each worker on one hardware thread
//   core     each worker on one core (all of its hardware threads)
//   l3, die, numa, package
//            processes take whole domains of that level (one process per domain as with the
//            paper's `numactl` runs when P equals the domain count); inside a process one arena
//            per domain, its workers bound to the domain
//
// Cores are filled before their second hardware threads unless `smtFirst` (--smt) is set.
// A plan the machine cannot hold throws InputError naming what the machine has.
#include <string>
#include <vector>

#include "topology/Topology.h"

namespace velobench {

enum class BindMode { None, Thread, Core, L3, Die, Numa, Package };

const char* bindModeName(BindMode m);
BindMode parseBindMode(const std::string& name);  // InputError for an unknown one
const char* bindModeNames();                       // "none|thread|core|l3|die|numa|package"

struct PlacementRequest {
  BindMode bind = BindMode::Core;
  int processes = 1;
  int threads = 1;  // per process
  bool smtFirst = false;
};

struct WorkerPlacement {
  std::vector<int> cpus;  // OS indices of the PUs it is bound to; empty: unbound
};

// One oneTBB arena: a placement domain of a process and the workers placed in it.
struct ArenaPlacement {
  std::string domain;     // "L3 3", "NUMA 1", "cores 0-15", "machine"
  std::vector<int> cpus;  // the domain's PUs
  std::vector<WorkerPlacement> workers;
};

struct ProcessPlacement {
  std::vector<int> cpus;  // union of its arenas' PUs
  std::vector<ArenaPlacement> arenas;
  int threads() const;
};

struct Placement {
  PlacementRequest request;
  std::vector<ProcessPlacement> processes;
  std::vector<int> boundCpus() const;  // every PU some worker is bound to, sorted (empty for none)
};

Placement planPlacement(const MachineTopology& machine, const PlacementRequest& request);

// "0-3,64-67"
std::string cpuListString(const std::vector<int>& cpus);

}  // namespace velobench
