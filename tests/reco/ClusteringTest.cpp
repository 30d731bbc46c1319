// The clustering (reco/Clustering.h) against the reference pixel clustering on the real MDF events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "events/MdfReader.h"
#include "events/ReferenceClustering.h"
#include "events/SuperPixel.h"
#include "events/SuperPixelMasks.h"
#include "reco/Clustering.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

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

TEST(Clustering, ClusterTimeIsItsEarliestSuperPixels) {
  // A cluster spanning two neighbouring SPs takes the earlier SP time (a front end time-stamps
  // the first hit); an isolated SP keeps its own; banks without times give hits without times.
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  SuperPixelMasks sps;
  sps.addPixel(3, 10, 7, 0.25f);   // SP (5, 1), bottom row of the SP ...
  sps.addPixel(3, 10, 8, 0.125f);  // ... and the pixel above it, in SP (5, 2): one cluster
  sps.addPixel(3, 10, 9, 0.5f);    // same SP (5, 2): its time stays the earlier 0.125
  sps.addPixel(3, 200, 100, -0.75f);  // isolated
  const RawBanks banks = sps.toBanks();
  ASSERT_TRUE(banks.hasTimes());
  ClusteringWorkspace ws;
  EventHits hits;
  clusterEvent(banks, g, ws, hits);
  ASSERT_EQ(hits.size(), 2u);
  ASSERT_EQ(hits.t.size(), 2u);
  std::vector<float> times(hits.t.begin(), hits.t.end());
  std::sort(times.begin(), times.end());
  EXPECT_EQ(times, (std::vector<float>{-0.75f, 0.125f}));

  SuperPixelMasks untimed;
  untimed.addPixel(3, 10, 7);
  untimed.addPixel(3, 10, 8, 0.5f);  // one pixel without a time: the banks carry none
  EXPECT_FALSE(untimed.hasTimes());
  clusterEvent(untimed.toBanks(), g, ws, hits);
  EXPECT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits.t.empty());
}
