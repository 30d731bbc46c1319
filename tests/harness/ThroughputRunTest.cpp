// A pinned run on this machine: every event reconstructed once, every worker on its planned PU
// (read back and sampled), the stage times and the software counters there.
#include "harness/ThroughputRun.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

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

// What was timed is what was validated: the timed events' tracks against one pass's, for the
// feeds and a timed input (the buffered feed once dropped the SP times, so its Upgrade 2 events
// were tracked without the time window: other tracks than the physics pass's).
TEST(ThroughputRun, TheTimedEventsGiveThePhysicsPassTracks) {
  const EventSource timed(test::testFilePath("upgrade2-event0-every20th-particle.json"),
                          test::dataPath("velo_geometry.bin"), GecConfig{});
  ASSERT_TRUE(timed.allHaveTimes());
  const auto machine = MachineTopology::discover();
  PipelineConfig config;
  config.backend = defaultBackend().selected;
  for (const EventSource* source : {&bundled(), &timed}) {
    std::vector<std::uint32_t> perEvent;
    Reconstruction reco(source->geometry(), config);
    for (std::size_t i = 0; i < source->size(); ++i) {
      reco.run((*source)[i]);
      perEvent.push_back(static_cast<std::uint32_t>(reco.tracks().size()));
    }
    for (FeedMode feed : {FeedMode::Buffered, FeedMode::Direct})
      for (bool instrumented : {true, false}) {
        ThroughputSpec spec;
        spec.placement = planPlacement(machine, {BindMode::None, 1, 2, false}).processes[0];
        spec.events = 2 * source->size() + 3;  // a last partial pass
        spec.feed = feed;
        spec.instrumented = instrumented;
        const ThroughputResult r = runThroughput(*source, config, spec);
        EXPECT_EQ(r.tracks, expectedTracks(perEvent, spec.events)) << feedModeName(feed);
        EXPECT_NO_THROW(checkTimedTracks(r.tracks, expectedTracks(perEvent, spec.events), "input"));
      }
  }
  // Without the times the timed input's event gives other tracks (the window refuses some
  // combinations): dropped times are not a no-op the comparison could miss by construction.
  Event untimed = timed[0];
  untimed.banks.spTime.clear();
  Reconstruction reco(timed.geometry(), config);
  reco.run(timed[0]);
  const auto withTimes = reco.tracks().hits;
  reco.run(untimed);
  EXPECT_NE(reco.tracks().hits, withTimes);
}

TEST(ThroughputRun, ExpectedTracksCycleOverTheEvents) {
  EXPECT_EQ(expectedTracks({}, 10), 0u);
  EXPECT_EQ(expectedTracks({5, 7, 11}, 0), 0u);
  EXPECT_EQ(expectedTracks({5, 7, 11}, 2), 12u);       // 5 + 7
  EXPECT_EQ(expectedTracks({5, 7, 11}, 3), 23u);
  EXPECT_EQ(expectedTracks({5, 7, 11}, 8), 2 * 23u + 12u);
  EXPECT_NO_THROW(checkTimedTracks(58, 58, "in.vpev"));
  try {
    checkTimedTracks(60, 58, "in.vpev");
    FAIL() << "no error for 60 tracks against 58";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("in.vpev"), std::string::npos) << what;
    EXPECT_NE(what.find("60"), std::string::npos) << what;
    EXPECT_NE(what.find("58"), std::string::npos) << what;
  }
}
