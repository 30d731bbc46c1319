// The window search (--search window, reco/Tracking-inl.h): each module's hits sorted by phi and
// every search over the hits of a window that holds whatever the cuts could take, so the tracks are
// the paper's search's but for the order in which ties are met (README, "The window search").
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"
#include "reco/TrackingContainers.h"
#include "tests/reco/TrackSets.h"
#include "validation/Validation.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
using Outcome = test::ReconstructionOutcome;
// The bundled events each overlaid with the next 3 (events/PileupMix.h): planes then hold the
// 128 hits or more that the windows are asked from here (about 270 on average).
struct Sample {
  std::vector<Event> events;
  VeloGeometry geometry;
};
const Sample& bundledEvents(int pileupMix) {
  static const Sample mixed = [] {
    SensorOffsetMap offsets;
    auto events = mixPileup(loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 30, &offsets), 4);
    return Sample{std::move(events), VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets)};
  }();
  static const Sample plain = [] {
    SensorOffsetMap offsets;
    auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 30, &offsets);
    return Sample{std::move(events), VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets)};
  }();
  return pileupMix == 4 ? mixed : plain;
}

// Windows from 128 hits in the seeding and the extension: on most planes of the overlays (about
// 270 hits each).
Outcome reconstruct(Backend b, Search search, int pileupMix = 4, int windowMinHits = 128, int extensionWindowMinHits = 128) {
  const Sample& s = bundledEvents(pileupMix);
  PipelineConfig config;
  config.backend = b;
  config.params.search = search;
  config.params.windowMinHits = windowMinHits;
  config.params.extensionWindowMinHits = extensionWindowMinHits;
  return test::reconstructAll(s.geometry, config, s.events);
}
}  // namespace

// Only the order differs: of the hits (by phi), which can break an exact tie of two scatters
// (raw hits sit on the pixel grid, so equal scatters happen) the other way, and of the extension's
// candidates (by phi), which decides which of two candidates takes a hit both want. Measured on
// the 30 mixed events' 34,885 tracks: 24 differ with the hits reordered alone, 37 with the
// candidates too, and as many with the extension's windows ten times wider, so it is the order,
// not the window; with the extension's window cut to 0.3 of its reach 113 differ, with the pair
// search's ranges two places short of N 166. Bound: 0.2%.
TEST_P(EveryBackend, TheWindowSearchGivesThePapersSearchsTracks) {
  const auto all = reconstruct(GetParam(), Search::All);
  const auto window = reconstruct(GetParam(), Search::Window);
  EXPECT_GT(all.physics.tracks, 20000u);
  EXPECT_LE(test::differingTracks(all.tracks, window.tracks), all.physics.tracks / 500);
  EXPECT_EQ(window.physics.fakes, all.physics.fakes);
  for (int c = 0; c < kNumCategories; ++c)
    EXPECT_NEAR(100 * window.physics.cut[c].efficiency(), 100 * all.physics.cut[c].efficiency(), 0.05) << kCategoryKeys[c];
}

// Why the window search can be the default: at today's occupancy (about 70 hits per plane, under
// the default --window-min-hits, and too few free hits for the shared-hit windows) it runs the
// paper's scans themselves, so its tracks are the paper's to the last one, order included.
TEST_P(EveryBackend, TheDefaultWindowSearchIsThePapersSearchAtMinimumBias) {
  const TrackingParameters defaults;
  EXPECT_EQ(defaults.search, Search::Window);
  EXPECT_EQ(trackingPreset("paper").search, Search::All);
  const auto all = reconstruct(GetParam(), Search::All, 1, defaults.windowMinHits, defaults.extensionWindowMinHits);
  const auto window = reconstruct(GetParam(), Search::Window, 1, defaults.windowMinHits, defaults.extensionWindowMinHits);
  EXPECT_GT(all.physics.tracks, 2000u);
  EXPECT_EQ(test::differingTracks(all.tracks, window.tracks), 0u);
  EXPECT_EQ(window.physics.tracks, all.physics.tracks);
}

// The seeding's windows alone, on the same planes in the same order (sorted by phi): the pairs
// searched in vectors ordered by where their windows lie give the seeds of the whole scan, hit
// for hit and scatter for scatter, on each plane triple of the 4-fold overlays (with wide and
// full windows among the pairs: the test fails when the wide ones are left out of the search).
TEST_P(EveryBackend, TheSeedingsWindowsFindTheWholeScansSeeds) {
  const Sample& s = bundledEvents(4);
  PipelineConfig config;
  config.backend = GetParam();
  Reconstruction reco(s.geometry, config);
  std::vector<PhiKey> order;
  PhiSortBuffers sort;
  std::size_t seeds = 0;
  for (std::size_t e = 0; e < 3; ++e) {
    reco.run(s.events[e]);
    for (int plane = 2; plane < kNumPlanes; plane += 3) {
      std::vector<std::int32_t> found[2];
      std::vector<float> scatter[2];
      for (int windowed = 0; windowed < 2; ++windowed) {
        TrackingParameters params;
        params.search = windowed ? Search::Window : Search::All;
        params.windowMinHits = 0;
        TrackingWorkspace ws;
        PlaneHits p0, p1, p2;
        loadPlaneByPhi(reco.hits(), plane, p0, order, sort);
        loadPlaneByPhi(reco.hits(), plane - 1, p1, order, sort);
        loadPlaneByPhi(reco.hits(), plane - 2, p2, order, sort);
        Candidates out;
        out.n = 0;
        tracker().seedCore(3, p0, p1, p2, params, ws, out);
        for (int c = 0; c < out.n; ++c) {
          const std::int32_t* row = ws.pool.row(out.track[c]);
          found[windowed].insert(found[windowed].end(), row, row + 3);
          scatter[windowed].push_back(out.scatter[c]);
        }
      }
      EXPECT_EQ(found[1], found[0]) << "event " << e << " plane " << plane;
      EXPECT_EQ(scatter[1], scatter[0]) << "event " << e << " plane " << plane;
      seeds += scatter[0].size();
    }
  }
  EXPECT_GT(seeds, 300u);
}

namespace {
// An event of random hits on rings around the beam, sizes[q] of them in plane q (half in each
// module), for the window search's choice of planes alone.
EventHits planesOfSizes(const std::array<int, kNumPlanes>& sizes, const TrackingBackend& tracker) {
  EventHits h;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> radius(5.f, 40.f), angle(-3.1f, 3.1f);
  for (int q = 0; q < kNumPlanes; ++q) {
    h.planePrefix[q] = static_cast<std::uint32_t>(h.size());
    for (int i = 0; i < sizes[q]; ++i) {
      const int second = i >= sizes[q] / 2;
      const float r = radius(rng), a = angle(rng);
      h.push(r * std::cos(a), r * std::sin(a), -300.f + 25.f * static_cast<float>(q) + (second ? 12.f : 0.f), i, 2 * q + second);
    }
  }
  h.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(h.size());
  tracker.computePhi(h);
  return h;
}
}  // namespace

// The sort by phi costs the same per hit on every backend, while what the windows save grows with
// the neighbouring planes' hits over the lanes: a plane of its backend's threshold (96 hits under
// 16 lanes) is sorted where it or a neighbour holds 24 hits per lane, at most 192. Planes of 150
// hits alone, as the minimum-bias planes that reach the threshold: sorted with 1 or 4 lanes, not
// with 8 (before, they were, and there the windows cost more than they saved) or 16 (under its
// threshold). One plane of 200 among planes of 100: the 16-lane backend sorts it, the 8-lane ones
// it and its two neighbours, the narrower ones every plane.
TEST_P(EveryBackend, APlaneIsSortedByPhiWhereItOrANeighbourHoldsTheThreshold) {
  const TrackingParameters params;
  ASSERT_EQ(params.search, Search::Window);
  ASSERT_EQ(std::min(params.windowMinHits, params.extensionWindowMinHits), 192);
  const int lanes = backendInfo(GetParam()).lanes;
  auto sortedPlanes = [&](const std::array<int, kNumPlanes>& sizes) {
    const EventHits h = planesOfSizes(sizes, tracker());
    TrackingWorkspace ws;
    TrackList out;
    tracker().findTracks(3, h, params, ws, out);
    return ws.planesLoadedByPhi;
  };
  std::array<int, kNumPlanes> sizes;
  sizes.fill(150);
  EXPECT_EQ(sortedPlanes(sizes), lanes < 8 ? kNumPlanes : 0);
  sizes.fill(100);
  sizes[10] = 200;
  EXPECT_EQ(sortedPlanes(sizes), lanes < 8 ? kNumPlanes : lanes == 8 ? 3 : 1);
  sizes.fill(200);
  EXPECT_EQ(sortedPlanes(sizes), kNumPlanes);
  sizes.fill(90);
  sizes[10] = 200;
  EXPECT_EQ(sortedPlanes(sizes), 1);  // neighbours under half the threshold are searched whole
}

// With hit times a seeding compare takes a time test too and costs about twice an untimed one,
// so the timed seeding's windows start from --window-min-hits-timed (96 for 16 lanes, half the
// untimed 192; docs/tuning.md): planes of 150 hits, none sorted without times on 8 or 16 lanes,
// are all sorted with them, and none again when the timed threshold is the untimed one.
TEST_P(EveryBackend, WithHitTimesTheSeedingsWindowsStartFromHalfTheHits) {
  TrackingParameters params;
  ASSERT_EQ(params.windowMinHitsTimed, params.windowMinHits / 2);
  ASSERT_GT(params.timeWindow, 0.f);
  const int lanes = backendInfo(GetParam()).lanes;
  std::array<int, kNumPlanes> sizes;
  sizes.fill(150);
  auto sortedPlanes = [&](bool timed) {
    EventHits h = planesOfSizes(sizes, tracker());
    if (timed) h.t.assign(h.size(), 0.f);
    TrackingWorkspace ws;
    TrackList out;
    tracker().findTracks(3, h, params, ws, out);
    return ws.planesLoadedByPhi;
  };
  EXPECT_EQ(sortedPlanes(false), lanes < 8 ? kNumPlanes : 0);
  EXPECT_EQ(sortedPlanes(true), kNumPlanes);
  params.windowMinHitsTimed = params.windowMinHits;
  EXPECT_EQ(sortedPlanes(true), lanes < 8 ? kNumPlanes : 0);
}
