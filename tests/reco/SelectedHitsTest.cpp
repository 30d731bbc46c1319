// The hits the steps after the tracking search (reco/SelectedHits.h): mayReach, the check that
// spares the closest-hit search a plane no hit of which the line can reach.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "kernels/KernelSet.h"
#include "kernels/simd/Backend.h"
#include "reco/Pipeline.h"
#include "reco/SelectedHits.h"
#include "tests/BundledSample.h"
#include "tests/TestData.h"

using namespace velobench;
using velobench::test::bundledSample;
using velobench::test::dataPath;

TEST(SelectedHits, ALinePastTheBeamAxisReachesNoHitAndOneThroughAHitDoes) {
  // One plane's hits on a ring of 6 mm to 8 mm radius at z = 100 mm.
  EventHits hits;
  for (int k = 0; k < 8; ++k) {
    const float r = 6.f + 0.25f * float(k), a = 0.7f * float(k);
    hits.push(r * std::cos(a), r * std::sin(a), 100.f + 0.1f * float(k), 0, 20);
  }
  for (int p = 11; p <= kNumPlanes; ++p) hits.planePrefix[p] = 8;  // plane 10 holds them
  SelectedHits s;
  const std::vector<std::int32_t> every(hits.size(), 1);
  s.select(kernelSet(defaultBackend().selected), hits, every.data());
  EXPECT_FLOAT_EQ(s.rMin[10], 6.f);
  EXPECT_FALSE(s.mayReach(10, 1.f, 0.f, 120.f, 0.05f, 0.f, 0.3f));   // at z = 100: x = 0, y = 0
  EXPECT_FALSE(s.mayReach(10, 4.f, 0.f, 100.f, 0.f, 0.f, 0.3f));     // 4 mm + 0.3 < 6
  EXPECT_TRUE(s.mayReach(10, 5.8f, 0.f, 100.f, 0.f, 0.f, 0.3f));     // 5.8 + 0.3 > 6
  EXPECT_TRUE(s.mayReach(10, hits.x[3], hits.y[3], 100.f, 0.f, 0.f, 0.01f));
  EXPECT_FALSE(s.mayReach(11, 20.f, 0.f, 100.f, 0.f, 0.f, 0.3f));    // no hits in the plane
}

TEST(SelectedHits, WhereNoHitIsInReachTheClosestHitSearchFindsNone) {
  // The tracks of the bundled events, each end's line (its two outermost hits) extrapolated into
  // every plane beyond it, as the end extension does: every plane mayReach refuses holds no hit
  // within the reach, and most of the planes towards the beam are refused.
  SensorOffsetMap offsets;
  const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 10, &offsets);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  Reconstruction reco(geometry, PipelineConfig{});
  const KernelSet& kernels = kernelSet(defaultBackend().selected);
  const float reach = 0.3f;
  std::size_t lines = 0, refused = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    const EventHits& h = reco.hits();
    const TrackList& tracks = reco.tracks();
    SelectedHits s;
    const std::vector<std::int32_t> every(h.size(), 1);
    s.select(kernels, h, every.data());
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      const std::int32_t* hit = tracks.hits.data() + tracks.offset[t];
      const int n = static_cast<int>(tracks.offset[t + 1] - tracks.offset[t]);
      for (int end = 0; end < 2; ++end) {
        const std::int32_t a = end ? hit[n - 1] : hit[0], b = end ? hit[n - 2] : hit[1];
        const float dz = h.z[a] - h.z[b];
        if (std::abs(dz) < 1.f) continue;
        const float tx = (h.x[a] - h.x[b]) / dz, ty = (h.y[a] - h.y[b]) / dz;
        const int step = end ? -1 : 1;
        for (int plane = planeOfModule(h.module[a]) + step; plane >= 0 && plane < kNumPlanes; plane += step) {
          const int begin = s.planeStart[plane], count = s.planeStart[plane + 1] - begin;
          ++lines;
          if (s.mayReach(plane, h.x[a], h.y[a], h.z[a], tx, ty, reach)) continue;
          ++refused;
          ASSERT_EQ(kernels.closestHit(s.x.data() + begin, s.y.data() + begin, s.z.data() + begin, s.available.data() + begin, count,
                                       h.x[a], h.y[a], h.z[a], tx, ty, reach * reach, nullptr),
                    -1);
        }
      }
    }
  }
  EXPECT_GT(lines, 10000u);
  EXPECT_GT(refused, lines / 10);
  RecordProperty("refused", std::to_string(refused) + " of " + std::to_string(lines));
}

TEST(SelectedHits, InXOrderEachPlaneHoldsTheSameHitsAndAnXRangeEveryHitInIt) {
  // Bundled events overlaid 4 at a time (about 280 hits per plane): the selection in x order is
  // each plane's hits permuted, by x bin and in hit order within one; the x range of a window
  // holds every hit whose x is in it, and that of a line every hit within the reach of it.
  const auto [events, geometry] = bundledSample("bsphiphi.vpev", 8, 4);
  Reconstruction reco(geometry, PipelineConfig{});
  const KernelSet& kernels = kernelSet(defaultBackend().selected);
  std::size_t windows = 0, inWindows = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    const EventHits& h = reco.hits();
    std::vector<std::int32_t> keep(h.size());
    for (std::size_t hit = 0; hit < h.size(); ++hit) keep[hit] = hit % 3 != 0;
    SelectedHits inHitOrder, inXOrder;
    inHitOrder.select(kernels, h, keep.data());
    inXOrder.select(kernels, h, keep.data(), true);
    ASSERT_FALSE(inHitOrder.byX);
    ASSERT_TRUE(inXOrder.byX);
    ASSERT_EQ(inHitOrder.planeStart, inXOrder.planeStart);
    for (int p = 0; p < kNumPlanes; ++p) {
      const std::int32_t begin = inXOrder.planeStart[p], end = inXOrder.planeStart[p + 1];
      std::vector<std::int32_t> a(inHitOrder.hit.begin() + begin, inHitOrder.hit.begin() + end);
      std::vector<std::int32_t> b(inXOrder.hit.begin() + begin, inXOrder.hit.begin() + end);
      std::vector<std::int32_t> kept;  // in hit order: the plane's hits whose flag is set
      for (auto hit = h.planePrefix[p]; hit < h.planePrefix[p + 1]; ++hit)
        if (keep[hit]) kept.push_back(static_cast<std::int32_t>(hit));
      ASSERT_EQ(a, kept) << "plane " << p;
      for (std::int32_t k = begin + 1; k < end; ++k) {
        const int binBefore = SelectedHits::xBinOf(inXOrder.x[k - 1]), bin = SelectedHits::xBinOf(inXOrder.x[k]);
        ASSERT_TRUE(binBefore < bin || (binBefore == bin && inXOrder.hit[k - 1] < inXOrder.hit[k]));
      }
      for (std::int32_t k = begin; k < end; ++k) {
        ASSERT_EQ(inXOrder.x[k], h.x[inXOrder.hit[k]]);
        ASSERT_EQ(inXOrder.z[k], h.z[inXOrder.hit[k]]);
      }
      std::sort(b.begin(), b.end());
      ASSERT_EQ(a, b);
      // Windows around each tenth hit; lines through it at a slope of 0.1 from z - 30 mm.
      for (std::int32_t k = begin; k < end; k += 10) {
        const float lo = inXOrder.x[k] - 0.7f, hi = inXOrder.x[k] + 2.2f;
        const auto [first, last] = inXOrder.xRange(p, lo, hi);
        const float z0 = inXOrder.z[k] - 30.f, x0 = inXOrder.x[k] - 3.f, reach = 0.3f;
        const auto [lineFirst, lineLast] = inXOrder.xRangeOfLine(p, x0, z0, 0.1f, reach);
        ++windows;
        for (std::int32_t i = begin; i < end; ++i) {
          const bool inside = inXOrder.x[i] >= lo && inXOrder.x[i] <= hi;
          inWindows += inside;
          if (inside) {
            ASSERT_TRUE(i >= first && i < last);
          }
          if (std::abs(x0 + 0.1f * (inXOrder.z[i] - z0) - inXOrder.x[i]) < reach) {
            ASSERT_TRUE(i >= lineFirst && i < lineLast);
          }
        }
        ASSERT_LT(last - first, end - begin);  // and not the whole plane
      }
    }
    EXPECT_EQ(inHitOrder.zMin, inXOrder.zMin);
    EXPECT_EQ(inHitOrder.rMin, inXOrder.rMin);
  }
  EXPECT_GT(windows, 500u);
  EXPECT_GT(inWindows, 5 * windows);
}

TEST(SelectedHits, AnXBinIsTheFloorOfTheMillimetreFromItsFirstEdgeClampedToTheBins) {
  // Bins of 1 mm from x = -64 mm: bin k holds [-64 + k, -63 + k); the first and last also hold
  // everything below and above, and a NaN (a line with no x) falls in the first, never outside.
  constexpr float inf = std::numeric_limits<float>::infinity();
  const std::pair<float, int> cases[] = {{-64.f, 0},  {-63.5f, 0}, {-63.f, 1},  {-0.25f, 63}, {0.f, 64},     {0.75f, 64},
                                         {62.9f, 126}, {63.f, 127}, {70.f, 127}, {-70.f, 0},   {-inf, 0},     {inf, 127},
                                         {std::numeric_limits<float>::quiet_NaN(), 0}, {1e30f, 127}, {-1e30f, 0}};
  for (const auto& [x, bin] : cases) EXPECT_EQ(SelectedHits::xBinOf(x), bin) << "x " << x;
  static_assert(SelectedHits::kXBins == 128 && SelectedHits::kXMin == -64.f && SelectedHits::kXBinWidth == 1.f, "the cases above");
}
