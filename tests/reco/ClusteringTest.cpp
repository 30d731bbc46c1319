// The clustering (reco/Clustering.h) against the reference pixel clustering on the real MDF events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "events/MdfReader.h"
#include "events/ReferenceClustering.h"
#include "events/SuperPixel.h"
#include "events/SuperPixelMasks.h"
#include "reco/Clustering.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

namespace {
// The same clusters as the reference pixel clustering: the same channel ids, and the same
// positions for each.
void expectSameClustersAsReference(const KernelSet& kernels, const RawBanks& banks, const VeloGeometry& g, ClusteringWorkspace& ws, const char* what) {
  EventHits hits;
  const auto summary = clusterEvent(kernels, banks, g, ws, hits);
  EXPECT_EQ(summary.errors.total(), 0u) << what;
  auto ref = referenceClusters(banks, g);
  ASSERT_EQ(hits.size(), ref.size()) << what;
  std::vector<std::uint32_t> a(hits.id.begin(), hits.id.end()), b;
  for (auto& r : ref) b.push_back(r.channel);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  ASSERT_EQ(a, b) << what;
  std::sort(ref.begin(), ref.end(), [](auto& x, auto& y) { return x.channel < y.channel; });
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const auto it = std::lower_bound(ref.begin(), ref.end(), std::uint32_t(hits.id[i]),
                                     [](const ReferenceCluster& r, std::uint32_t c) { return r.channel < c; });
    ASSERT_NEAR(hits.x[i], it->x, 1e-4) << what;
    ASSERT_NEAR(hits.y[i], it->y, 1e-4) << what;
  }
}

// f(index, event, geometry) for every event of the bundled MDF file.
template <class F>
void forEachMdfEvent(F&& f) {
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  MdfReader mdf(dataPath("minbias_2018_10events.mdf"));
  for (std::size_t e = 0; e < mdf.eventCount(); ++e) f(e, mdf.vpEvent(e), g);
}

// The banks of an event whose one bank is sensor 0's: `words`, its count first.
RawBanks sensorZeroBanks(std::vector<std::uint32_t> words) {
  RawBanks banks;
  banks.clear();
  banks.words = std::move(words);
  for (int s = 1; s <= kNumSensors; ++s) banks.offset[s] = static_cast<std::uint32_t>(banks.words.size());
  return banks;
}
}  // namespace

TEST_P(EveryBackend, ClusteringMatchesReferenceOnEverySensorOfTheRealMdfEvents) {
  ClusteringWorkspace ws;
  forEachMdfEvent([&](std::size_t e, const Event& ev, const VeloGeometry& g) {
    expectSameClustersAsReference(kernels(), ev.banks, g, ws, ("event " + std::to_string(e)).c_str());
  });
}

TEST_P(EveryBackend, ClusteringMatchesReferenceWhateverTheOrderOfTheWords) {
  // The union-find takes a cluster's first sub-SP as its root and resolves the roots in one pass
  // in bank order; that must hold in any order of the words, not only the front end's.
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  MdfReader mdf(dataPath("minbias_2018_10events.mdf"));
  ClusteringWorkspace ws;
  std::mt19937 rng(7);
  for (std::size_t e = 0; e < mdf.eventCount(); ++e) {
    Event ev = mdf.vpEvent(e);
    for (int sensor = 0; sensor < kNumSensors; ++sensor) {
      auto* first = ev.banks.words.data() + ev.banks.offset[sensor];
      auto* end = ev.banks.words.data() + ev.banks.offset[sensor + 1];
      if (end - first > 2) std::shuffle(first + 1, end, rng);  // word 0 is the count
    }
    expectSameClustersAsReference(kernels(), ev.banks, g, ws, ("shuffled event " + std::to_string(e)).c_str());
  }
  // One cluster through 120 SPs (a staircase of pixels over columns 0 to 239 of the first chip),
  // its words last to first: every union joins a new SP to the tree grown so far from the far end.
  SuperPixelMasks stair;
  for (int col = 0; col < 240; ++col) stair.addPixel(5, col, 40 + col / 3);
  RawBanks banks = stair.toBanks();
  auto* first = banks.words.data() + banks.offset[5];
  std::reverse(first + 1, banks.words.data() + banks.offset[6]);
  expectSameClustersAsReference(kernels(), banks, g, ws, "reversed staircase");
  EventHits hits;
  EXPECT_EQ(clusterEvent(kernels(), banks, g, ws, hits).clusters, 1u);
}

TEST_P(EveryBackend, ClusteringGivesTheScalarBackendsHitsBitForBit) {
  // The backend's kernel only parts a bank's words by their isolated flag; the clusters, their
  // order and every bit of their positions must be the scalar backend's, for the front end's
  // order and for shuffled banks (the duplicate-checked pass).
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  MdfReader mdf(dataPath("minbias_2018_10events.mdf"));
  ClusteringWorkspace ws, scalarWs;
  std::mt19937 rng(11);
  for (std::size_t e = 0; e < mdf.eventCount(); ++e) {
    Event ev = mdf.vpEvent(e);
    for (bool shuffled : {false, true}) {
      if (shuffled)
        for (int sensor = 0; sensor < kNumSensors; ++sensor) {
          auto* first = ev.banks.words.data() + ev.banks.offset[sensor];
          auto* end = ev.banks.words.data() + ev.banks.offset[sensor + 1];
          if (end - first > 2) std::shuffle(first + 1, end, rng);
        }
      EventHits hits, expected;
      clusterEvent(kernels(), ev.banks, g, ws, hits);
      clusterEvent(kernelSet(Backend::Scalar), ev.banks, g, scalarWs, expected);
      const std::string what = "event " + std::to_string(e) + (shuffled ? " shuffled" : "");
      ASSERT_GT(expected.size(), 500u) << what;  // a real event, not an empty decoding
      ASSERT_EQ(hits.size(), expected.size()) << what;
      for (std::size_t i = 0; i < hits.size(); ++i) {
        ASSERT_EQ(hits.id[i], expected.id[i]) << what << " hit " << i;
        ASSERT_EQ(hits.x[i], expected.x[i]) << what << " hit " << i;
        ASSERT_EQ(hits.y[i], expected.y[i]) << what << " hit " << i;
        ASSERT_EQ(hits.z[i], expected.z[i]) << what << " hit " << i;
      }
      EXPECT_EQ(hits.planePrefix, expected.planePrefix) << what;
    }
  }
}

TEST_P(EveryBackend, ClusteringCountsBadBanksInsteadOfCrashing) {
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  // Sensor 0: count past the end, an empty SP word, a reserved bit, a column past 383, a duplicate.
  RawBanks banks = sensorZeroBanks({10, encodeSuperPixel({0x01, 1, 1, true}), 0u | (2u << 8), (1u << 25) | 1u,
                                    encodeSuperPixel({1, 0, 0, false}) | (400u << 14), encodeSuperPixel({0x01, 1, 1, true})});
  ClusteringWorkspace ws;
  EventHits hits;
  const auto r = clusterEvent(kernels(), banks, g, ws, hits);
  EXPECT_EQ(r.clusters, 1u);
  EXPECT_EQ(r.errors.countPastEnd, 1u);
  EXPECT_EQ(r.errors.emptySpWords, 1u);
  EXPECT_EQ(r.errors.outOfRange, 2u);
  EXPECT_EQ(r.errors.duplicatedSps, 1u);
  banks.version[0] = 3;
  EXPECT_EQ(clusterEvent(kernels(), banks, g, ws, hits).errors.unknownVersion, 1u);
}

TEST_P(EveryBackend, ClusteringBanksInAddressOrderGiveTheHitsOfTheDuplicateCheckedPass) {
  // A bank whose addresses strictly increase (the front end's order) skips the duplicate check
  // and resolves its isolated SPs in a loop of their own; a bank that does not is resolved in one
  // pass in bank order. Each real bank, once with a copy of its first word appended (a duplicate:
  // the second path, which drops it), must give the same hits bit for bit, in the same order.
  ClusteringWorkspace ws;
  forEachMdfEvent([&](std::size_t e, const Event& ev, const VeloGeometry& g) {
    RawBanks duplicated;
    duplicated.clear();
    std::size_t banksWithWords = 0;
    for (int sensor = 0; sensor < kNumSensors; ++sensor) {
      const auto bank = ev.banks.bank(sensor);
      duplicated.offset[sensor] = static_cast<std::uint32_t>(duplicated.words.size());
      if (bank.empty()) continue;
      ASSERT_EQ(bank[0] + 1, bank.size()) << "event " << e << " sensor " << sensor;
      for (std::size_t k = 2; k < bank.size(); ++k)
        ASSERT_GT(spAddress(bank[k]), spAddress(bank[k - 1])) << "event " << e << " sensor " << sensor << ": the MDF banks are in address order";
      duplicated.words.insert(duplicated.words.end(), bank.begin(), bank.end());
      if (bank.size() > 1) {
        duplicated.words.push_back(bank[1]);
        ++duplicated.words[duplicated.offset[sensor]];
        ++banksWithWords;
      }
    }
    duplicated.offset[kNumSensors] = static_cast<std::uint32_t>(duplicated.words.size());
    ASSERT_GT(banksWithWords, 100u);
    EventHits ordered, checked;
    clusterEvent(kernels(), ev.banks, g, ws, ordered);
    EXPECT_EQ(clusterEvent(kernels(), duplicated, g, ws, checked).errors.duplicatedSps, banksWithWords);
    ASSERT_EQ(ordered.size(), checked.size()) << "event " << e;
    for (std::size_t i = 0; i < ordered.size(); ++i) {
      ASSERT_EQ(ordered.id[i], checked.id[i]) << "event " << e << " hit " << i;
      ASSERT_EQ(ordered.module[i], checked.module[i]) << "event " << e << " hit " << i;
      ASSERT_EQ(ordered.x[i], checked.x[i]) << "event " << e << " hit " << i;
      ASSERT_EQ(ordered.y[i], checked.y[i]) << "event " << e << " hit " << i;
      ASSERT_EQ(ordered.z[i], checked.z[i]) << "event " << e << " hit " << i;
    }
    EXPECT_EQ(ordered.planePrefix, checked.planePrefix) << "event " << e;
  });
}

TEST_P(EveryBackend, ClusteringCountsBadWordsOfABankInAddressOrder) {
  // The same checks as above in the path for banks whose addresses increase: an empty SP word, a
  // reserved bit, a column past 383, in that order of address around one good isolated SP.
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  ClusteringWorkspace ws;
  EventHits hits;
  const auto r = clusterEvent(kernels(), sensorZeroBanks({4, 0u | (2u << 8), encodeSuperPixel({0x01, 1, 1, true}),
                                               encodeSuperPixel({0x01, 2, 1, true}) | (1u << 25), encodeSuperPixel({1, 0, 0, false}) | (400u << 14)}),
                              g, ws, hits);
  EXPECT_EQ(r.clusters, 1u);
  EXPECT_EQ(r.errors.emptySpWords, 1u);
  EXPECT_EQ(r.errors.outOfRange, 2u);
  EXPECT_EQ(r.errors.duplicatedSps, 0u);
  EXPECT_EQ(r.errors.total(), 3u);
}

TEST_P(EveryBackend, ClusteringTimeIsTheEarliestSuperPixels) {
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
  clusterEvent(kernels(), banks, g, ws, hits);
  ASSERT_EQ(hits.size(), 2u);
  ASSERT_EQ(hits.t.size(), 2u);
  std::vector<float> times(hits.t.begin(), hits.t.end());
  std::sort(times.begin(), times.end());
  EXPECT_EQ(times, (std::vector<float>{-0.75f, 0.125f}));

  SuperPixelMasks untimed;
  untimed.addPixel(3, 10, 7);
  untimed.addPixel(3, 10, 8, 0.5f);  // one pixel without a time: the banks carry none
  EXPECT_FALSE(untimed.hasTimes());
  clusterEvent(kernels(), untimed.toBanks(), g, ws, hits);
  EXPECT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits.t.empty());
}
