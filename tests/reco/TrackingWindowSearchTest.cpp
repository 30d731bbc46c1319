// The window search (--search window, reco/Tracking-inl.h): each module's hits sorted by phi and
// every search over the hits of a window that holds whatever the cuts could take, so the tracks are
// the paper's search's but for the order in which ties are met (README, "The window search").
#include <gtest/gtest.h>

#include <algorithm>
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
