// 4D tracking (reco/TrackTime.h, the timed paths of reco/Tracking-inl.h and of the merging stage)
// on the bundled Bs->phi phi events given hit times: each particle a time, each of its clusters
// that time plus its flight from the particle's beam point, then digitised again so that the SPs
// carry them (--hits raw). The window must keep what consistent times allow and refuse what
// random ones give, and every backend must agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "events/Digitiser.h"
#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "events/SimulatedTimes.h"
#include "events/TimeResolution.h"
#include "reco/Pipeline.h"
#include "reco/TrackTime.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"
#include "tests/reco/TrackSets.h"
#include "validation/Validation.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
enum class Times { None, Consistent, Random };

struct Sample {
  std::vector<Event> events;
  VeloGeometry geometry;
};

// The bundled events with times: Consistent (every particle its own, events/SimulatedTimes.h:
// the Upgrade 2 particles' spread, flying the way its eta points), Random (every cluster at
// random over +-0.35 ns), or None.
const Sample& sample(Times mode) {
  static std::map<Times, Sample> cache;
  if (auto it = cache.find(mode); it != cache.end()) return it->second;
  SensorOffsetMap offsets;
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 40, &offsets);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  const Digitiser digitiser(geometry);
  if (mode == Times::Consistent)
    for (auto& ev : events) simulateHitTimes(ev, {SimulatedTimesModel::Particle, 0.22f, 12345}, digitiser);
  if (mode == Times::Random) {
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> spread(-0.35f, 0.35f);
    for (auto& ev : events) {
      auto& t = ev.truth.clusters.t;
      t.resize(ev.truth.clusters.size());
      for (auto& x : t) x = spread(rng);
      digitiser.digitise(ev);
    }
  }
  return cache.emplace(mode, Sample{std::move(events), geometry}).first->second;
}

using Outcome = test::ReconstructionOutcome;
Outcome reconstruct(Times mode, Backend b, HitSource hits, float window, Search search = Search::All, int pileupMix = 1) {
  const Sample& s = sample(mode);
  static std::map<Times, std::vector<Event>> mixed;
  if (pileupMix > 1 && !mixed.count(mode)) mixed[mode] = mixPileup(std::vector<Event>(s.events.begin(), s.events.begin() + 8), pileupMix);
  const std::vector<Event>& events = pileupMix > 1 ? mixed[mode] : s.events;
  PipelineConfig config;
  config.backend = b;
  config.hits = hits;
  config.params.timeWindow = window;
  config.params.search = search;
  // Windows on most planes of these overlays (about 270 hits each), in the seeding and the extension.
  config.params.windowMinHits = config.params.extensionWindowMinHits = 128;
  return test::reconstructAll(s.geometry, config, events);
}
double velo(const ValidationResult& r) { return 100 * r.cut[int(Category::Velo)].efficiency(); }
}  // namespace

TEST(TrackTime, TheSuperPixelsCarryTheClustersTimes) {
  const auto& s = sample(Times::Consistent);
  EXPECT_TRUE(s.events[0].banks.hasTimes());
  EXPECT_FALSE(sample(Times::None).events[0].banks.hasTimes());
}

TEST(TrackTime, AWindowOfZeroIsTheTrackingWithoutTimes) {
  const Backend b = defaultBackend().selected;
  for (HitSource hits : {HitSource::Raw, HitSource::Mc}) {
    const auto off = reconstruct(Times::Consistent, b, hits, 0.f);
    const auto untimed = reconstruct(Times::None, b, hits, 0.1f);  // no times: the window is not used
    EXPECT_EQ(off.tracks, untimed.tracks);
  }
}

TEST(TrackTime, ConsistentTimesKeepTheTracksAndRandomOnesAreRefused) {
  // With the particles' own times the window loses almost nothing and takes no more fakes; with
  // every cluster at a random time over 0.7 ns, three hits rarely agree within 0.1 ns.
  const Backend b = defaultBackend().selected;
  for (HitSource hits : {HitSource::Raw, HitSource::Mc}) {
    const auto untimed = reconstruct(Times::None, b, hits, 0.1f).physics;
    const auto timed = reconstruct(Times::Consistent, b, hits, 0.1f).physics;
    const auto random = reconstruct(Times::Random, b, hits, 0.1f).physics;
    EXPECT_GE(velo(timed), velo(untimed) - 0.3);
    EXPECT_LE(timed.fakeRate(), untimed.fakeRate());
    EXPECT_LT(velo(random), 50.0);
    EXPECT_TRUE(timed.hasTimes);
    // Efficiency against the particles' times: every bin the sample's times fill is near the total.
    const auto& bins = timed.timeBins;
    std::uint64_t filled = 0;
    for (std::size_t i = 0; i < bins.reconstructible.size(); ++i) {
      filled += bins.reconstructible[i];
      if (bins.reconstructible[i] > 100) {
        EXPECT_GT(double(bins.reconstructed[i]) / double(bins.reconstructible[i]), 0.95) << "bin " << i;
      }
    }
    EXPECT_EQ(filled, timed.cut[int(Category::Velo)].reconstructible);
  }
}

TEST(TrackTime, ParticlesFarFromTheBeamLineKeepTheirEfficiency) {
  // Secondaries (a closest approach to the beam of 1 mm or more): their lines may pass the beam
  // between their hits or meet it beyond every collision, where flying away from the beam point
  // would fold their flight time back (events/FlightTime.h). With their own times the window
  // loses few of them.
  const Backend b = defaultBackend().selected;
  auto farEfficiency = [](const ValidationResult& r, std::uint64_t& n) {
    std::uint64_t found = 0;
    n = 0;
    for (std::size_t i = 0; i < r.docazBins.reconstructible.size(); ++i)
      if (r.docazBins.edges[i] >= 1.0) {
        n += r.docazBins.reconstructible[i];
        found += r.docazBins.reconstructed[i];
      }
    return n ? 100.0 * double(found) / double(n) : 0.0;
  };
  std::uint64_t n = 0, nTimed = 0;
  const double untimed = farEfficiency(reconstruct(Times::None, b, HitSource::Raw, 0.1f).physics, n);
  const double timed = farEfficiency(reconstruct(Times::Consistent, b, HitSource::Raw, 0.1f).physics, nTimed);
  EXPECT_EQ(n, nTimed);
  EXPECT_GT(n, 100u);
  // 490 particles: 91.8% untimed and timed; with a per-hit |z - zBeam| in the SIMD tracker's
  // frames 88.6% (times from events/SimulatedTimes.h; 91.4% and 88.2% with the uniform times
  // this test drew itself until 2026-12-25).
  EXPECT_GE(timed, untimed - 1.0) << n << " particles";
}

TEST(TrackTime, ATimeResolutionWellInsideTheWindowKeepsTheTracksAndOneBeyondItLosesThem) {
  // SP times measured with 10 ps errors: the differences the 0.1 ns window sees grow by a few
  // tens of ps at most, so the efficiency stays; with 1 ns errors (10 windows) three hits rarely
  // agree and most tracks are lost.
  const Backend b = defaultBackend().selected;
  const Sample& s = sample(Times::Consistent);
  PipelineConfig config;
  config.backend = b;
  config.params.timeWindow = 0.1f;
  const auto exact = test::reconstructAll(s.geometry, config, s.events).physics;
  auto smeared = [&](float sigma) {
    std::vector<Event> events = s.events;
    smearSuperPixelTimes(events, {sigma, 5});
    return test::reconstructAll(s.geometry, config, events).physics;
  };
  EXPECT_GE(velo(smeared(0.01f)), velo(exact) - 0.5);
  EXPECT_LT(velo(smeared(1.0f)), 50.0);
}

TEST(TrackTime, TheWindowSearchKeepsTheTimes) {
  // Timed and windowed together (the SIMD tracker's fourth variant), on 8 events each overlaid
  // with 3 more so that planes hold the 128 hits or more the windows are asked from: the same tracks as the
  // timed search over whole planes, but for ties broken in another hit order.
  const Backend b = defaultBackend().selected;
  const auto all = reconstruct(Times::Consistent, b, HitSource::Raw, 0.1f, Search::All, 4);
  const auto window = reconstruct(Times::Consistent, b, HitSource::Raw, 0.1f, Search::Window, 4);
  EXPECT_GT(all.physics.tracks, 2000u);
  EXPECT_LE(test::differingTracks(all.tracks, window.tracks), 20u);
  EXPECT_EQ(window.physics.fakes, all.physics.fakes);
}

TEST_P(EveryBackend, TimedTracksMatchTheScalarBackend) {
  static const auto scalar = reconstruct(Times::Consistent, Backend::Scalar, HitSource::Raw, 0.1f).tracks;
  const auto mine = reconstruct(Times::Consistent, GetParam(), HitSource::Raw, 0.1f).tracks;
  // SSE has no FMA (tests/reco/BackendAgreementTest.cpp): a few tracks may differ.
  EXPECT_LE(test::differingTracks(mine, scalar), GetParam() == Backend::Sse ? 6u : 0u);
}
