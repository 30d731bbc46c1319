// The planes as the window search loads them (reco/TrackingContainers.h): each module's hits in
// phi order, equal phis in hit order, so that every backend and every path sees the same order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "reco/Pipeline.h"
#include "reco/Tracking.h"
#include "tests/BundledSample.h"

using namespace velobench;
using velobench::test::bundledSample;

namespace {
// The order std::stable_sort gives: by phi, ties by index.
std::vector<std::int32_t> stableOrder(const std::vector<float>& phi) {
  std::vector<std::int32_t> idx(phi.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](std::int32_t a, std::int32_t b) { return phi[a] < phi[b]; });
  return idx;
}
}  // namespace

TEST(SortByPhi, GivesTheStableOrderWithTiesClumpsAndOneValue) {
  std::mt19937 rng(7);
  PhiSortBuffers buffers;
  std::vector<PhiKey> out;
  // Spread keys; keys on a coarse grid (many ties, each bucket's insertion sort meets them);
  // a clump at one end (most keys in few buckets); a single value; and the sizes 0 to 3.
  std::vector<std::vector<float>> cases;
  for (int n : {0, 1, 2, 3, 17, 300}) {
    std::uniform_real_distribution<float> u(-1.6f, 1.6f);
    std::vector<float> v(static_cast<std::size_t>(n));
    for (auto& x : v) x = u(rng);
    cases.push_back(v);
  }
  {
    std::uniform_int_distribution<int> g(0, 20);
    std::vector<float> v(400);
    for (auto& x : v) x = 0.1f * static_cast<float>(g(rng));
    cases.push_back(v);
  }
  {
    std::exponential_distribution<float> e(50.f);
    std::vector<float> v(250);
    for (auto& x : v) x = -3.f + e(rng);
    v[100] = 3.1f;
    cases.push_back(v);
  }
  cases.push_back(std::vector<float>(64, 0.25f));
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& phi = cases[c];
    out.assign(phi.size(), PhiKey{});
    constexpr std::int32_t kFirst = 1000;
    sortByPhi(phi.data(), kFirst, phi.size(), out.data(), buffers);
    const auto expected = stableOrder(phi);
    ASSERT_EQ(out.size(), expected.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      ASSERT_EQ(out[i].hit, kFirst + expected[i]) << "case " << c << " place " << i;
      ASSERT_EQ(out[i].phi, phi[static_cast<std::size_t>(expected[i])]) << "case " << c << " place " << i;
    }
  }
}

TEST(SortByPhi, KeepsEveryKeyWhenAPhiIsNotANumber) {
  // The clustering never makes one; a corrupted position must not lose or repeat a hit.
  std::vector<float> phi = {0.3f, std::numeric_limits<float>::quiet_NaN(), -0.2f, 0.1f, std::numeric_limits<float>::quiet_NaN(), 0.f};
  std::vector<PhiKey> out(phi.size());
  PhiSortBuffers buffers;
  sortByPhi(phi.data(), 0, phi.size(), out.data(), buffers);
  std::vector<std::int32_t> hits;
  for (const auto& k : out) hits.push_back(k.hit);
  std::sort(hits.begin(), hits.end());
  EXPECT_EQ(hits, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(LoadPlaneByPhi, EachModulesHitsInPhiOrderWithTheirColumns) {
  // Bundled Bs->phi phi events overlaid 4 at a time: planes of a few hundred hits in two modules.
  const auto [events, geometry] = bundledSample("bsphiphi.vpev", 8, 4);
  Reconstruction reco(geometry, PipelineConfig{});
  std::vector<PhiKey> order;
  PhiSortBuffers sort;
  PlaneHits p;
  int planes = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    const EventHits& h = reco.hits();
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      const int begin = static_cast<int>(h.planePrefix[plane]), n = static_cast<int>(h.planePrefix[plane + 1]) - begin;
      if (n == 0) continue;
      loadPlaneByPhi(h, plane, p, order, sort);
      ASSERT_EQ(p.n, n);
      ASSERT_TRUE(p.byPhi);
      // Per module: the hits of that module, in the stable phi order of their hit indices.
      std::vector<std::int32_t> loaded(p.hit.get(), p.hit.get() + n), expected;
      for (int m : {h.module[begin], h.module[begin + n - 1]}) {
        std::vector<float> phi;
        std::vector<std::int32_t> hitOf;
        for (int k = begin; k < begin + n; ++k)
          if (h.module[k] == m) phi.push_back(h.phi[k]), hitOf.push_back(k);
        for (std::int32_t i : stableOrder(phi)) expected.push_back(hitOf[static_cast<std::size_t>(i)]);
        if (h.module[begin] == h.module[begin + n - 1]) break;
      }
      ASSERT_EQ(loaded, expected) << "plane " << plane;
      for (int i = 0; i < n; ++i) {
        const std::int32_t k = p.hit[i];
        ASSERT_EQ(p.x[i], h.x[k]);
        ASSERT_EQ(p.y[i], h.y[k]);
        ASSERT_EQ(p.z[i], h.z[k]);
        ASSERT_EQ(p.phi[i], h.phi[k]);
        ASSERT_EQ(p.module[i], h.module[k]);
      }
      // The z range of the first module's hits (setZRange) as loaded.
      float zMin = 1e30f, zMax = -1e30f;
      for (int i = 0; i < n && p.module[i] == p.module[0]; ++i) zMin = std::min(zMin, p.z[i]), zMax = std::max(zMax, p.z[i]);
      EXPECT_EQ(p.zMin[0], zMin);
      EXPECT_EQ(p.zMax[0], zMax);
      ++planes;
    }
  }
  EXPECT_GT(planes, 100);
}

TEST(LoadPlaneByPhi, CarriesTheHitTimesInTheSameOrder) {
  // A plane of two modules built by hand, with a time per hit that names the hit.
  EventHits h;
  const float phis[] = {0.5f, -0.5f, 0.1f, 2.0f, 1.0f, 1.5f, 1.0f};
  const int modules[] = {0, 0, 0, 1, 1, 1, 1};
  for (int i = 0; i < 7; ++i) {
    h.push(std::cos(phis[i]), std::sin(phis[i]), modules[i] ? 12.f : -12.f, i, modules[i]);
    h.phi.push_back(phis[i]);
    h.t.push_back(100.f + static_cast<float>(i));
  }
  for (int plane = 1; plane <= kNumPlanes; ++plane) h.planePrefix[plane] = 7;
  std::vector<PhiKey> order;
  PhiSortBuffers sort;
  PlaneHits p;
  loadPlaneByPhi(h, 0, p, order, sort);
  ASSERT_EQ(p.n, 7);
  const std::vector<std::int32_t> expected = {1, 2, 0, 4, 6, 5, 3};
  EXPECT_EQ(std::vector<std::int32_t>(p.hit.get(), p.hit.get() + 7), expected);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(p.t[i], 100.f + static_cast<float>(expected[i]));
}
