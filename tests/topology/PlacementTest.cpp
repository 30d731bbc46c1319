// Placement plans on the paper's two machines (synthetic hwloc topologies numbered as Linux
// numbers them: the second hardware threads after all first ones) and on this machine.
#include "topology/Placement.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <numeric>

#include "events/Error.h"
#include "topology/Topology.h"

using namespace velobench;

namespace {

// Dual-socket Xeon Gold 6130 (paper, section 3.1): 2 packages, one NUMA node each, 16 cores x 2.
const char* kXeon6130 = "pack:2 [numa] l3:1 core:16 pu:2(indexes=2*32:1*2)";
// Single-socket EPYC 7702: 8 compute dies, 16 L3 domains (CCX) of 4 cores, SMT2, NPS1.
const char* kEpyc7702 = "pack:1 [numa] die:8 l3:2 core:4 pu:2(indexes=2*64:1*2)";

std::vector<int> range(int from, int to) {  // [from, to)
  std::vector<int> v(static_cast<std::size_t>(to - from));
  std::iota(v.begin(), v.end(), from);
  return v;
}

std::vector<int> join(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  return a;
}

}  // namespace

TEST(Topology, XeonGold6130) {
  const auto m = MachineTopology::fromSynthetic(kXeon6130);
  EXPECT_EQ(m.packages, 2);
  EXPECT_EQ(m.numaNodes, 2);
  EXPECT_EQ(m.cores, 32);
  EXPECT_EQ(m.pus.size(), 64u);
  EXPECT_EQ(m.threadsPerCore(), 2);
  // Core 0's hardware threads are PUs 0 and 32 (Linux numbering).
  EXPECT_EQ(m.pus[0].os, 0);
  EXPECT_EQ(m.pus[1].os, 32);
  EXPECT_EQ(m.pus[1].smtRank, 1);
}

TEST(Placement, OneProcessPerNumaNodeOnTheXeon) {
  const auto m = MachineTopology::fromSynthetic(kXeon6130);
  const auto plan = planPlacement(m, {BindMode::Numa, 2, 32, false});
  ASSERT_EQ(plan.processes.size(), 2u);
  EXPECT_EQ(plan.processes[0].cpus, join(range(0, 16), range(32, 48)));
  EXPECT_EQ(plan.processes[1].cpus, join(range(16, 32), range(48, 64)));
  for (const auto& p : plan.processes) {
    ASSERT_EQ(p.arenas.size(), 1u);
    EXPECT_EQ(p.threads(), 32);
    for (const auto& w : p.arenas[0].workers) EXPECT_EQ(w.cpus, p.cpus);  // bound to its node
  }
}

TEST(Placement, CoresBeforeSecondHardwareThreads) {
  const auto m = MachineTopology::fromSynthetic(kXeon6130);
  const auto plan = planPlacement(m, {BindMode::Thread, 1, 34, false});
  const auto& workers = plan.processes[0].arenas[0].workers;
  ASSERT_EQ(workers.size(), 34u);
  for (int t = 0; t < 32; ++t) EXPECT_EQ(workers[static_cast<std::size_t>(t)].cpus, std::vector<int>{t});  // one per core first
  EXPECT_EQ(workers[32].cpus, std::vector<int>{32});  // then core 0's second thread
  EXPECT_EQ(workers[33].cpus, std::vector<int>{33});
  const auto smt = planPlacement(m, {BindMode::Thread, 1, 4, true});
  const auto& packed = smt.processes[0].arenas[0].workers;
  EXPECT_EQ(packed[0].cpus, std::vector<int>{0});
  EXPECT_EQ(packed[1].cpus, std::vector<int>{32});
  EXPECT_EQ(packed[2].cpus, std::vector<int>{1});
  EXPECT_EQ(packed[3].cpus, std::vector<int>{33});
  // --bind core: a worker may use both hardware threads of its core.
  const auto core = planPlacement(m, {BindMode::Core, 1, 2, false});
  EXPECT_EQ(core.processes[0].arenas[0].workers[1].cpus, (std::vector<int>{1, 33}));
}

TEST(Placement, RefusesWhatTheMachineCannotHold) {
  const auto m = MachineTopology::fromSynthetic(kXeon6130);
  const auto message = [&](PlacementRequest r) {
    try {
      planPlacement(m, r);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({BindMode::Numa, 3, 1, false}).find("2 NUMA nodes"), std::string::npos);  // says what it has
  EXPECT_NE(message({BindMode::Thread, 1, 65, false}).find("64 hardware threads"), std::string::npos);
  EXPECT_FALSE(message({BindMode::Numa, 2, 33, false}).empty());  // 32 PUs per node
  EXPECT_FALSE(message({BindMode::Die, 1, 1, false}).empty());    // no die level in this description
  EXPECT_THROW(parseBindMode("socket"), InputError);
}

TEST(Topology, Epyc7702) {
  const auto m = MachineTopology::fromSynthetic(kEpyc7702);
  EXPECT_EQ(m.packages, 1);
  EXPECT_EQ(m.numaNodes, 1);
  EXPECT_EQ(m.dies, 8);
  EXPECT_EQ(m.l3Domains, 16);
  EXPECT_EQ(m.cores, 64);
  EXPECT_EQ(m.pus.size(), 128u);
}

TEST(Placement, OneProcessPerDieOnTheEpyc) {
  const auto m = MachineTopology::fromSynthetic(kEpyc7702);
  const auto plan = planPlacement(m, {BindMode::Die, 8, 16, false});
  ASSERT_EQ(plan.processes.size(), 8u);
  for (int d = 0; d < 8; ++d) {
    const auto& p = plan.processes[static_cast<std::size_t>(d)];
    EXPECT_EQ(p.cpus, join(range(8 * d, 8 * d + 8), range(64 + 8 * d, 64 + 8 * d + 8))) << "die " << d;
    EXPECT_EQ(p.threads(), 16);
  }
  // One process over the whole package, bound per L3: 16 arenas, threads dealt round-robin.
  const auto l3 = planPlacement(m, {BindMode::L3, 1, 32, false});
  ASSERT_EQ(l3.processes[0].arenas.size(), 16u);
  for (std::size_t a = 0; a < 16; ++a) {
    EXPECT_EQ(l3.processes[0].arenas[a].workers.size(), 2u);
    EXPECT_EQ(l3.processes[0].arenas[a].cpus, join(range(4 * int(a), 4 * int(a) + 4), range(64 + 4 * int(a), 68 + 4 * int(a))));
  }
  // Fewer threads than domains: only the domains that get one have an arena.
  EXPECT_EQ(planPlacement(m, {BindMode::L3, 1, 3, false}).processes[0].arenas.size(), 3u);
  EXPECT_THROW(planPlacement(m, {BindMode::Numa, 2, 1, false}), InputError);  // NPS1: one node
  EXPECT_THROW(planPlacement(m, {BindMode::Die, 3, 1, false}), InputError);   // 8 dies do not split in 3
}

TEST(Topology, ThisMachine) {
  const auto m = MachineTopology::discover();
  EXPECT_TRUE(m.isThisMachine);
  EXPECT_EQ(static_cast<long>(m.pus.size()), sysconf(_SC_NPROCESSORS_ONLN));
  EXPECT_GE(m.cores, 1);
  EXPECT_FALSE(m.kernelRelease.empty());
  const auto plan = planPlacement(m, {BindMode::Core, 1, m.cores, false});
  const auto& workers = plan.processes[0].arenas[0].workers;
  ASSERT_EQ(static_cast<int>(workers.size()), m.cores);
  std::vector<int> used;
  for (const auto& w : workers) used.insert(used.end(), w.cpus.begin(), w.cpus.end());
  std::sort(used.begin(), used.end());
  EXPECT_EQ(used.size(), m.pus.size() / static_cast<std::size_t>(m.threadsPerCore()) * static_cast<std::size_t>(m.threadsPerCore()));
  EXPECT_TRUE(std::adjacent_find(used.begin(), used.end()) == used.end());  // no PU twice
  EXPECT_THROW(planPlacement(m, {BindMode::Thread, 1, static_cast<int>(m.pus.size()) + 1, false}), InputError);
}

TEST(Topology, ThisMachineAsDescribed) {
  // This VM as hwloc shows it: 1 package, 1 NUMA node, 2 cores, each with its own L3.
  const auto m = MachineTopology::fromSynthetic("pack:1 [numa] l3:2 core:1 pu:1");
  const auto plan = planPlacement(m, {BindMode::L3, 2, 1, false});
  ASSERT_EQ(plan.processes.size(), 2u);
  EXPECT_EQ(plan.processes[0].cpus, std::vector<int>{0});
  EXPECT_EQ(plan.processes[1].cpus, std::vector<int>{1});
  EXPECT_THROW(planPlacement(m, {BindMode::Core, 2, 2, false}), InputError);
  EXPECT_EQ(planPlacement(m, {BindMode::None, 1, 2, false}).boundCpus(), std::vector<int>{});
}

TEST(Placement, CpuListString) {
  EXPECT_EQ(cpuListString({3, 0, 1, 2, 64, 65, 7}), "0-3,7,64-65");
  EXPECT_EQ(cpuListString({}), "");
}

TEST(Topology, BadDescriptionsAreInputErrors) {
  EXPECT_THROW(MachineTopology::fromSynthetic("pack:two"), InputError);
  EXPECT_THROW(MachineTopology::fromXml("/nonexistent/topology.xml"), InputError);
}
