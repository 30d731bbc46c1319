// The window search (--search window, reco/Tracking-inl.h): each module's hits sorted by phi and
// the seeding's searches over the hits of a window. The third-hit window follows from the seeding
// cut, so with a pair window of the whole circle the tracks are the paper's search's; the default
// pair window changes the physics by little (README).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"
#include "tests/reco/TrackSets.h"
#include "validation/Validation.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
using Outcome = test::ReconstructionOutcome;
// The bundled events each overlaid with the next 3 (events/PileupMix.h): planes then hold the
// 128 hits or more that the windows are asked from here (about 270 on average).
Outcome reconstruct(Backend b, Search search) {
  SensorOffsetMap offsets;
  static const auto events = mixPileup(loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 30, &offsets), 4);
  static const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  PipelineConfig config;
  config.backend = b;
  config.params.search = search;
  config.params.windowMinHits = 128;  // windows on most planes of these overlays (about 270 hits each)
  return test::reconstructAll(geometry, config, events);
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
