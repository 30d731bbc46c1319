// Every backend finds the scalar backend's tracks on the bundled events, track for track. The
// FMA backends (scalar through std::fma, avx2 and the AVX-512 family) compute every scatter with
// one rounding and agree exactly; SSE has no FMA, so its multiply and add round twice and a
// triplet whose scatter lies within a rounding of a cut, or of another triplet's, can go the other
// way. Measured on the 100 bundled Bs->phi phi events: 3 of 29483 tracks differ, in 2 events;
// the bound below allows a little more, far less than any change of the algorithm makes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "events/EventFile.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"
#include "tests/reco/TrackSets.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
using Tracks = std::vector<std::vector<std::int32_t>>;  // per event: each track's hit ids, sorted

std::vector<std::set<std::vector<std::int32_t>>> tracksOf(Backend b) {
  SensorOffsetMap offsets;
  static const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 0, &offsets);
  static const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  PipelineConfig config;
  config.backend = b;
  Reconstruction reco(geometry, config);
  std::vector<std::set<std::vector<std::int32_t>>> out;
  for (const auto& ev : events) {
    reco.run(ev);
    out.push_back(test::trackSetOf(reco));
  }
  return out;
}
}  // namespace

TEST_P(EveryBackend, PhysicsTrackListsMatchTheScalarBackend) {
  static const auto scalar = tracksOf(Backend::Scalar);
  const auto mine = tracksOf(GetParam());
  ASSERT_EQ(mine.size(), scalar.size());
  std::size_t differing = 0, events = 0, total = 0;
  for (std::size_t e = 0; e < mine.size(); ++e) {
    std::vector<std::vector<std::int32_t>> onlyMine, onlyScalar;
    std::set_difference(mine[e].begin(), mine[e].end(), scalar[e].begin(), scalar[e].end(), std::back_inserter(onlyMine));
    std::set_difference(scalar[e].begin(), scalar[e].end(), mine[e].begin(), mine[e].end(), std::back_inserter(onlyScalar));
    differing += std::max(onlyMine.size(), onlyScalar.size());
    events += !onlyMine.empty() || !onlyScalar.empty();
    total += scalar[e].size();
  }
  if (GetParam() == Backend::Sse) {
    EXPECT_LE(differing, 6u) << "of " << total << " tracks, in " << events << " events";
    EXPECT_LE(events, 3u);
  } else {
    EXPECT_EQ(differing, 0u) << "of " << total << " tracks, in " << events << " events";
  }
}
