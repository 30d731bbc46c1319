// A pinned run on this machine: every event reconstructed once, every worker on its planned PU
// (read back and sampled), the stage times and the software counters there.
#include "harness/ThroughputRun.h"

#include <gtest/gtest.h>

#include "tests/TestData.h"
#include "kernels/simd/Backend.h"
#include "topology/Topology.h"

using namespace velobench;

namespace {
const EventSource& bundled() {
  static const EventSource source(test::dataPath("minbias.vpev"), test::dataPath("velo_geometry.bin"), GecConfig{});
  return source;
}
}  // namespace

TEST(ThroughputRun, PinnedWorkersAndEveryEvent) {
  const auto machine = MachineTopology::discover();
  const auto plan = planPlacement(machine, {BindMode::Thread, 1, static_cast<int>(machine.pus.size()), false});
  const CounterPlan counters({"task-clock", "context-switches", "cycles"});
  for (FeedMode feed : {FeedMode::Buffered, FeedMode::Direct}) {
    ThroughputSpec spec;
    spec.placement = plan.processes[0];
    spec.events = 300;
    spec.feed = feed;
    spec.counters = &counters;
    PipelineConfig config;
    config.backend = defaultBackend().selected;
    const ThroughputResult r = runThroughput(bundled(), config, spec);
    std::size_t events = 0;
    ASSERT_EQ(r.workers.size(), machine.pus.size());
    for (std::size_t w = 0; w < r.workers.size(); ++w) {
      const auto& want = spec.placement.arenas[0].workers[w].cpus;
      EXPECT_EQ(r.workers[w].boundTo, want);
      for (int c : r.workers[w].cpusSeen) EXPECT_EQ(c, want[0]);
      events += r.workers[w].events;
    }
    EXPECT_EQ(events, 300u);
    EXPECT_EQ(r.doneTicks.size(), 300u);
    EXPECT_GT(r.doneTicks.front(), r.startTick);
    EXPECT_GT(r.rate.eventsPerSecond, 0);
    EXPECT_GT(r.stages.seeding, 0u);
    EXPECT_EQ(r.eventMicroseconds.count, 300u);
    ASSERT_EQ(r.counterSums.size(), 3u);
    if (counters.counters()[0].source != CounterSource::Unavailable) {
      EXPECT_GT(r.counterSums[0], 0u);  // task-clock ns
    }
  }
}

TEST(ThroughputRun, UninstrumentedKeepsOnlyCompletions) {
  const auto machine = MachineTopology::discover();
  ThroughputSpec spec;
  spec.placement = planPlacement(machine, {BindMode::None, 1, 1, false}).processes[0];
  spec.events = 100;
  spec.instrumented = false;
  PipelineConfig config;
  config.backend = defaultBackend().selected;
  const ThroughputResult r = runThroughput(bundled(), config, spec);
  EXPECT_EQ(r.doneTicks.size(), 100u);
  EXPECT_EQ(r.eventMicroseconds.count, 0u);
  EXPECT_EQ(r.stages.seeding, 0u);
  EXPECT_TRUE(r.workers[0].cpusSeen.empty());
}
