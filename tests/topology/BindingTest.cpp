// Binding on this machine: each thread bound to a PU reads that binding back and runs there.
#include "topology/Binding.h"

#include <gtest/gtest.h>

#include <thread>

#include "topology/Topology.h"

using namespace velobench;

TEST(Binding, EveryPuReadsBackAndRunsWhereBound) {
  const auto m = MachineTopology::discover();
  for (const auto& pu : m.pus) {
    std::vector<int> bound;
    std::vector<int> seen;
    std::thread t([&] {
      bindThisThread({pu.os});
      bound = thisThreadBinding();
      for (int i = 0; i < 200; ++i) {
        seen.push_back(currentCpu());
        std::this_thread::yield();
      }
    });
    t.join();
    EXPECT_EQ(bound, std::vector<int>{pu.os});
    for (int c : seen) EXPECT_EQ(c, pu.os);
  }
}

TEST(Binding, EmptyListUnbinds) {
  const auto m = MachineTopology::discover();
  std::vector<int> bound;
  std::thread t([&] {
    bindThisThread({m.pus.front().os});
    bindThisThread({});
    bound = thisThreadBinding();
  });
  t.join();
  EXPECT_EQ(bound.size(), m.pus.size());
}
