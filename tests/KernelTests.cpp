// Every kernel on every backend this CPU runs agrees with the scalar reference; backends the
// CPU lacks are reported as skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "events/EventFile.h"
#include "events/MdfReader.h"
#include "events/ReferenceClustering.h"
#include "events/SuperPixel.h"
#include "validation/Validation.h"
#include "kernels/CandidateCounts.h"
#include "kernels/KernelSet.h"
#include "kernels/SpTables.h"
#include "reco/Clustering.h"
#include "reco/Gec.h"
#include "reco/Pipeline.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"

using namespace velobench;
using velobench::test::dataPath;


namespace {
// Hits whose every column is a distinct function of the input index, so that a field moved with
// another hit's value, or left behind, is seen.
struct Columns {
  std::vector<float> x, y, z, phi;
  std::vector<std::int32_t> hit, module;
  explicit Columns(int n) : x(n + kSlack), y(n + kSlack), z(n + kSlack), phi(n + kSlack), hit(n + kSlack), module(n + kSlack) {}
  HitColumns view() { return {x.data(), y.data(), z.data(), phi.data(), hit.data(), module.data()}; }
  ConstHitColumns cview() const { return {x.data(), y.data(), z.data(), phi.data(), hit.data(), module.data()}; }
};

void checkCompress(const KernelSet& kernels, CompressMethod m, const std::vector<std::int32_t>& drop, bool inPlace) {
  const int n = static_cast<int>(drop.size());
  Columns in(n), out(n);
  for (int i = 0; i < n; ++i) {
    in.x[i] = float(i) + 0.5f;
    in.y[i] = -float(i);
    in.z[i] = float(i * i);
    in.phi[i] = 0.01f * float(i);
    in.hit[i] = 1000 + i;
    in.module[i] = i % 52;
  }
  Columns& dst = inPlace ? in : out;
  const int k = kernels.compressHits(m, in.cview(), drop.data(), n, dst.view());
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (!drop[i]) kept.push_back(i);
  ASSERT_EQ(k, int(kept.size())) << compressMethodName(m);
  for (int j = 0; j < k; ++j) {
    const int i = kept[j];
    ASSERT_EQ(dst.x[j], float(i) + 0.5f) << compressMethodName(m) << " hit " << j;
    ASSERT_EQ(dst.y[j], -float(i)) << compressMethodName(m);
    ASSERT_EQ(dst.z[j], float(i * i)) << compressMethodName(m);
    ASSERT_EQ(dst.phi[j], 0.01f * float(i)) << compressMethodName(m);
    ASSERT_EQ(dst.hit[j], 1000 + i) << compressMethodName(m);
    ASSERT_EQ(dst.module[j], i % 52) << compressMethodName(m);
  }
}
}  // namespace

TEST_P(EveryBackend, CompressEveryMaskOf8LanesAndSamplesOf16InEveryFieldAndInPlace) {
  for (CompressMethod m : kAllCompressMethods) {
    if (!kernels().hasCompressMethod(m)) {
      std::vector<std::int32_t> drop(4, 0);
      EXPECT_THROW(checkCompress(kernels(), m, drop, false), std::invalid_argument) << compressMethodName(m);
      continue;
    }
    for (const bool inPlace : {false, true}) {
      for (int mask = 0; mask < 256; ++mask) {
        std::vector<std::int32_t> drop(8);
        for (int b = 0; b < 8; ++b) drop[b] = (mask >> b) & 1;
        checkCompress(kernels(), m, drop, inPlace);
      }
      std::mt19937 rng(7);
      for (int s = 0; s < 300; ++s) {
        std::vector<std::int32_t> drop(16);
        const auto mask = rng() & 0xFFFF;
        for (int b = 0; b < 16; ++b) drop[b] = (mask >> b) & 1;
        checkCompress(kernels(), m, drop, inPlace);
      }
      for (int n : {0, 1, 3, 5, 7, 13, 15, 17, 100}) {  // empty input and tails shorter than a vector
        std::vector<std::int32_t> drop(n);
        for (int i = 0; i < n; ++i) drop[i] = (i * 7 + 3) % 3 == 0;
        checkCompress(kernels(), m, drop, inPlace);
      }
    }
  }
}

TEST_P(EveryBackend, NearestPhiMatchesBruteForceForEveryN) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> phi(-3.14159f, 3.14159f);
  for (int n : kCandidateCounts) {
    for (int n1 : {0, 1, 5, 37}) {
      const int n0 = 41;
      std::vector<float> p1(n1 + kSlack), p0(n0);
      for (auto& v : p1) v = phi(rng);
      for (auto& v : p0) v = phi(rng);
      std::vector<std::int32_t> out(std::size_t(std::max(n1, 1)) * n);
      kernels().nearestPhi(n, p1.data(), n1, p0.data(), n0, out.data());
      for (int i = 0; i < n1; ++i) {
        std::vector<int> order(n0);
        std::iota(order.begin(), order.end(), 0);
        auto dist = [&](int j) {
          const float d = std::fabs(p1[i] - p0[j]);
          return std::min(d, 6.28318531f - d);
        };
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist(a) < dist(b); });
        for (int k = 0; k < n; ++k) ASSERT_EQ(out[std::size_t(i) * n + k], order[k]) << "N=" << n << " hit " << i << " k " << k;
      }
    }
  }
}

TEST_P(EveryBackend, FastAtan2MaximumErrorOverTheFullRange) {
  std::vector<float> y, x;
  for (int i = 0; i < 20000; ++i) {
    const double a = -3.14159265 + 6.2831853 * i / 20000.0;
    const double r = 0.1 + 40.0 * ((i * 7919) % 1000) / 1000.0;
    x.push_back(float(r * std::cos(a)));
    y.push_back(float(r * std::sin(a)));
  }
  x.push_back(0.f), y.push_back(1.f);
  x.push_back(-1.f), y.push_back(0.f);
  std::vector<float> out(x.size() + kSlack);
  kernels().atan2(y.data(), x.data(), out.data(), int(x.size()));
  double maxErr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double d = std::fabs(double(out[i]) - std::atan2(double(y[i]), double(x[i])));
    d = std::min(d, 2 * M_PI - d);
    maxErr = std::max(maxErr, d);
  }
  RecordProperty("max_error_rad", std::to_string(maxErr));
  EXPECT_LT(maxErr, 2e-5);
}

TEST(SpTables, AgreeWithBruteForcePixelClusteringForEveryPattern) {
  const auto& t = spTables();
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  for (int m = 1; m < 256; ++m) {
    RawBanks banks = makeRawBanks([&] {
      std::array<std::vector<std::uint32_t>, kNumSensors> w;
      w[5].push_back(encodeSuperPixel({std::uint8_t(m), 10, 20, true}));
      return w;
    }());
    const auto ref = referenceClusters(banks, g, {.keepPixels = true});
    ASSERT_EQ(int(ref.size()), t.pattern[m].components) << "mask " << m;
    ASSERT_EQ(t.moments[m].pixels, __builtin_popcount(m));
  }
  // Adjacency: two SPs in each direction, every pair of single-pixel patterns.
  for (int d = 0; d < 8; ++d)
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) {
        const int dc = kSpNeighbours[d][0], dr = kSpNeighbours[d][1];
        const int ca = a >> 2, ra = a & 3, cb = 2 * dc + (b >> 2), rb = 4 * dr + (b & 3);
        const bool touch = std::abs(ca - cb) <= 1 && std::abs(ra - rb) <= 1;
        ASSERT_EQ(spAdjacent(t, d, std::uint8_t(1 << a), std::uint8_t(1 << b)), touch);
      }
}

TEST(Clustering, MatchesReferenceOnEverySensorOfTheRealMdfEvents) {
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  MdfReader mdf(dataPath("minbias_2018_10events.mdf"));
  ClusteringWorkspace ws;
  EventHits hits;
  for (std::size_t e = 0; e < mdf.eventCount(); ++e) {
    const Event ev = mdf.vpEvent(e);
    const auto summary = clusterEvent(ev.banks, g, ws, hits);
    EXPECT_EQ(summary.errors.total(), 0u);
    auto ref = referenceClusters(ev.banks, g);
    ASSERT_EQ(hits.size(), ref.size()) << "event " << e;
    std::vector<std::uint32_t> a(hits.id.begin(), hits.id.end()), b;
    for (auto& r : ref) b.push_back(r.channel);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b);
    // Same positions for the same cluster ids.
    std::sort(ref.begin(), ref.end(), [](auto& x, auto& y) { return x.channel < y.channel; });
    for (std::size_t i = 0; i < hits.size(); ++i) {
      const auto it = std::lower_bound(ref.begin(), ref.end(), std::uint32_t(hits.id[i]),
                                       [](const ReferenceCluster& r, std::uint32_t c) { return r.channel < c; });
      ASSERT_NEAR(hits.x[i], it->x, 1e-4);
      ASSERT_NEAR(hits.y[i], it->y, 1e-4);
    }
  }
}

TEST(Clustering, CountsBadBanksInsteadOfCrashing) {
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  RawBanks banks;
  banks.clear();
  // Sensor 0: count past the end, an empty SP word, a reserved bit, a column past 383, a duplicate.
  banks.words = {10, encodeSuperPixel({0x01, 1, 1, true}), 0u | (2u << 8), (1u << 25) | 1u, encodeSuperPixel({1, 0, 0, false}) | (400u << 14),
                 encodeSuperPixel({0x01, 1, 1, true})};
  for (int s = 1; s <= kNumSensors; ++s) banks.offset[s] = static_cast<std::uint32_t>(banks.words.size());
  ClusteringWorkspace ws;
  EventHits hits;
  const auto r = clusterEvent(banks, g, ws, hits);
  EXPECT_EQ(r.clusters, 1u);
  EXPECT_EQ(r.errors.countPastEnd, 1u);
  EXPECT_EQ(r.errors.emptySpWords, 1u);
  EXPECT_EQ(r.errors.outOfRange, 2u);
  EXPECT_EQ(r.errors.duplicatedSps, 1u);
  banks.version[0] = 3;
  EXPECT_EQ(clusterEvent(banks, g, ws, hits).errors.unknownVersion, 1u);
}

TEST(Gec, DropsTheLargestFraction) {
  std::vector<std::uint64_t> sps(100);
  std::iota(sps.begin(), sps.end(), 1);
  const auto r = applyGec(sps, parseGec("0.07"));
  EXPECT_EQ(r.dropped, 7u);
  EXPECT_EQ(r.threshold, 93u);
  EXPECT_EQ(applyGec(sps, parseGec("off")).dropped, 0u);
  GecConfig abs;
  abs.mode = GecConfig::Mode::MaxSps;
  abs.maxSps = 50;
  EXPECT_EQ(applyGec(sps, abs).kept.size(), 50u);
  EXPECT_THROW(parseGec("1.5"), std::invalid_argument);
}

namespace {
ValidationResult validateBundled(Backend b, HitSource hits, int events) {
  SensorOffsetMap offsets;  // clustered in the frame the events were made in, as validate does
  const auto evs = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), events, &offsets);
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  PipelineConfig cfg;
  cfg.backend = b;
  cfg.hits = hits;
  Reconstruction reco(g, cfg);
  Validator v;
  for (const auto& ev : evs) {
    reco.run(ev);
    v.addEvent(ev.truth, reco.trackMcClusters(ev.truth));
  }
  return v.result();
}
}  // namespace

TEST_P(EveryBackend, PhysicsAgreesWithScalarWithinTolerance) {
  const auto scalar = validateBundled(Backend::Scalar, HitSource::Mc, 100);
  const auto mine = validateBundled(GetParam(), HitSource::Mc, 100);
  for (int c = 0; c < kNumCategories; ++c) {
    EXPECT_NEAR(100 * mine.cut[c].efficiency(), 100 * scalar.cut[c].efficiency(), 0.3) << kCategoryKeys[c];
  }
  EXPECT_NEAR(100 * mine.fakeRate(), 100 * scalar.fakeRate(), 0.3);
}

TEST(Pipeline, RawAndMcHitsAgreeAndReachAFloor) {
  const Backend b = defaultBackend().selected;
  const auto mc = validateBundled(b, HitSource::Mc, 100);
  const auto raw = validateBundled(b, HitSource::Raw, 100);
  // A floor well below the paper's figures, far above what a broken tracker gets; the paper
  // targets are checked on the 500 shared events by the benchmark notes, not here.
  EXPECT_GT(mc.cut[int(Category::Velo)].efficiency(), 0.95);
  EXPECT_LT(mc.fakeRate(), 0.03);
  for (int c = 0; c < kNumCategories; ++c)
    EXPECT_NEAR(100 * raw.cut[c].efficiency(), 100 * mc.cut[c].efficiency(), 0.5) << kCategoryKeys[c];
}
