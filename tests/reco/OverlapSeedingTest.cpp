// Overlap seeds (reco/OverlapSeeding.h) on hand-made inputs.
#include <gtest/gtest.h>

#include "reco/OverlapSeeding.h"
#include "reco/Pipeline.h"
#include "tests/BundledSample.h"
#include "tests/EveryBackend.h"
#include "tests/reco/TrackingFixtures.h"

using namespace velobench;
using namespace velobench::test;

TEST_P(EveryBackend, OverlapSeedsMakeThreeHitTracksFromAPairInOnePlane) {
  // Plane p: module 2p at z = 25p, module 2p+1 at z = 25p + 12.5 mm. Line A crosses both modules
  // of plane 10 and module 22 of plane 11; line B the same at plane 5, but its third hit is 0.3
  // mm off (0.09 mm^2); line C at plane 15, with one hit of its pair already on a track.
  struct Hit {
    int module;
    float x, y;
  };
  auto onLine = [](float x0, float tx, float y0, float ty, int module, float offset = 0.f) {
    const float z = 25.f * float(module / 2) + 12.5f * float(module % 2);
    return Hit{module, x0 + tx * z + offset, y0 + ty * z};
  };
  std::vector<Hit> list = {onLine(1.f, 0.01f, 2.f, -0.005f, 20), onLine(1.f, 0.01f, 2.f, -0.005f, 21), onLine(1.f, 0.01f, 2.f, -0.005f, 22),
                           {22, 30.f, 30.f},  // noise beside it
                           onLine(-3.f, 0.02f, 1.f, 0.01f, 10), onLine(-3.f, 0.02f, 1.f, 0.01f, 11), onLine(-3.f, 0.02f, 1.f, 0.01f, 12, 0.3f),
                           onLine(5.f, 0.f, 5.f, 0.f, 30), onLine(5.f, 0.f, 5.f, 0.f, 31), onLine(5.f, 0.f, 5.f, 0.f, 32)};
  std::sort(list.begin(), list.end(), [](const Hit& a, const Hit& b) { return a.module < b.module; });
  EventHits hits;
  for (int p = 0, k = 0; p < kNumPlanes; ++p) {
    hits.planePrefix[p] = static_cast<std::uint32_t>(hits.size());
    for (; k < int(list.size()) && list[k].module / 2 == p; ++k)
      hits.push(list[k].x, list[k].y, 25.f * float(p) + 12.5f * float(list[k].module % 2), static_cast<std::int32_t>(hits.size()), list[k].module);
  }
  hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(hits.size());
  auto hitAt = [&](int module, float x) {
    for (std::size_t h = 0; h < hits.size(); ++h)
      if (hits.module[h] == module && std::abs(hits.x[h] - x) < 1e-3f) return static_cast<std::int32_t>(h);
    return std::int32_t(-1);
  };
  TrackList tracks;
  addTrack(tracks, {hitAt(32, 5.f), hitAt(30, 5.f)});  // holds a hit of pair C and C's third hit
  TrackingParameters params;
  OverlapSeedWorkspace ws;
  FreeHits free;
  free.collect(kernels(), hits, tracks);
  params.overlapSeeds = false;
  EXPECT_EQ(seedOverlapPairs(kernels(), hits, params, free, ws, tracks), 0);
  params.overlapSeeds = true;
  EXPECT_EQ(seedOverlapPairs(kernels(), hits, params, free, ws, tracks), 1);
  ASSERT_EQ(tracks.size(), 2u);
  const std::vector<std::int32_t> expected = {hitAt(22, 1.f + 0.01f * 275.f), hitAt(21, 1.f + 0.01f * 262.5f), hitAt(20, 1.f + 0.01f * 250.f)};
  EXPECT_EQ(std::vector<std::int32_t>(tracks.hits.begin() + tracks.offset[1], tracks.hits.end()), expected);
}

TEST_P(EveryBackend, OverlapSeedsInXOrderAreTheSameOnOverlaidEvents) {
  // Bundled events overlaid 4 at a time, tracked without overlap seeds; then the seeds of the
  // free hits in hit order (every pair of the plane's two modules, the whole next plane) and in x
  // order (--search window: the pair's x window, the x range within reach of the line). The x
  // ranges hold every hit the cuts can take and ties are broken by the hits, so the tracks must
  // be the same, track for track.
  int seeds = 0, xOrdered = 0;
  onOverlaidEvents(GetParam(), [](TrackingParameters& p) { p.overlapSeeds = false; }, [&](const Reconstruction& reco) {
    TrackList inHitOrder = reco.tracks(), inXOrder = reco.tracks();
    TrackingParameters params;
    OverlapSeedWorkspace ws;
    FreeHits free;
    free.collect(kernels(), reco.hits(), inHitOrder);
    const int n = seedOverlapPairs(kernels(), reco.hits(), params, free, ws, inHitOrder);
    free.collect(kernels(), reco.hits(), inXOrder, true);
    xOrdered += free.byPlane.byX;
    EXPECT_EQ(seedOverlapPairs(kernels(), reco.hits(), params, free, ws, inXOrder), n);
    EXPECT_EQ(inHitOrder.hits, inXOrder.hits);
    EXPECT_EQ(inHitOrder.scatter, inXOrder.scatter);
    seeds += n;
  });
  EXPECT_GT(seeds, 50);     // enough seeds for the comparison to mean something
  EXPECT_GT(xOrdered, 3);   // and the x order was used
}

TEST(OverlapSeeding, APlaneInXBinsIsPartedByModuleWithEachBinsStartOfTheOther) {
  // The free hits of overlaid bundled events in x bins: each plane's first-module hits, in the
  // selection's order, and the other module's, with otherStart[bin] counting the other's hits in
  // the bins below, as a plain count over the selection gives them.
  int planes = 0;
  onOverlaidEvents(defaultBackend().selected, [](TrackingParameters&) {}, [&](const Reconstruction& reco) {
    FreeHits free;
    free.collect(kernelSet(defaultBackend().selected), reco.hits(), reco.tracks(), true);
    const SelectedHits& f = free.byPlane;
    if (!f.byX) return;
    OverlapSeedWorkspace ws;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      const int firstCount = partPlaneByModule(reco.hits(), f, plane, ws);
      std::vector<std::int32_t> first, other;
      std::array<std::int32_t, SelectedHits::kXBins + 1> start{};
      for (std::int32_t k = f.planeStart[plane]; k < f.planeStart[plane + 1]; ++k) {
        if (reco.hits().module[f.hit[k]] == 2 * plane) {
          first.push_back(k);
        } else {
          other.push_back(k);
          for (int bin = SelectedHits::xBinOf(f.x[k]) + 1; bin <= SelectedHits::kXBins; ++bin) ++start[bin];
        }
      }
      ASSERT_EQ(std::vector<std::int32_t>(ws.firstModuleHits.begin(), ws.firstModuleHits.begin() + firstCount), first) << "plane " << plane;
      ASSERT_EQ(std::vector<std::int32_t>(ws.otherHit.begin(), ws.otherHit.begin() + std::ptrdiff_t(other.size())), other) << "plane " << plane;
      for (std::size_t q = 0; q < other.size(); ++q) ASSERT_EQ(ws.otherX[q], f.x[other[q]]);
      ASSERT_EQ(ws.otherStart, start) << "plane " << plane;
      planes += !other.empty() && firstCount > 0;
    }
  });
  EXPECT_GT(planes, 20);  // planes with hits in both modules were parted
}
