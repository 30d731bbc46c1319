// The sharing of extension hits (reco/ExtensionHitSharing.h): a candidate that lost its closest
// hit to a closer one takes the closest free hit instead; on a plane sorted by phi that search
// runs over each module's phi window of the cut's reach.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reco/ExtensionHitSharing.h"
#include "reco/Pipeline.h"
#include "reco/Tracking.h"
#include "tests/BundledSample.h"

using namespace velobench;
using velobench::test::bundledSample;

TEST(ExtensionHitSharing, OnAPlaneSortedByPhiTheLosersTakeTheSameHitsAsOverTheWholePlane) {
  // The densest plane away from z = 0 of bundled events overlaid 4 at a time, loaded sorted by
  // phi; two candidates on lines from the origin aimed 0.05 mm beside every third hit, so that
  // one of each pair loses it. With a 2 mm reach (4 mm^2) the losers find other hits, over the
  // whole plane in index order and over the phi windows: the same hit for each, the same flags.
  const auto [events, geometry] = bundledSample("bsphiphi.vpev", 12, 4);
  Reconstruction reco(geometry, PipelineConfig{});
  constexpr float kMaxScatter = 4.f;
  std::vector<PhiKey> order;
  PhiSortBuffers sort;
  int retaken = 0, losers = 0;
  for (const auto& ev : events) {
    reco.run(ev);
    const EventHits& h = reco.hits();
    int plane = -1;
    for (int p = 0; p < kNumPlanes; ++p) {
      const auto n = h.planePrefix[p + 1] - h.planePrefix[p];
      if (n > 0 && std::abs(h.z[h.planePrefix[p]]) > 50.f && (plane < 0 || n > h.planePrefix[plane + 1] - h.planePrefix[plane])) plane = p;
    }
    ASSERT_GE(plane, 0);
    PlaneHits byPhi, whole;
    loadPlaneByPhi(h, plane, byPhi, order, sort);
    loadPlaneByPhi(h, plane, whole, order, sort);
    whole.byPhi = false;
    ASSERT_TRUE(byPhi.byPhi);
    Candidates in;
    in.reserve(std::size_t(byPhi.n));
    for (int j = 0; j < byPhi.n; j += 3) {
      for (const float offset : {0.05f, -0.04f}) {
        const float x = byPhi.x[j] + offset, y = byPhi.y[j] + 0.5f * offset, z = byPhi.z[j];
        const int k = in.n++;
        in.x0[k] = 0.f, in.y0[k] = 0.f, in.z0[k] = 0.f;
        in.x1[k] = 1.2f * x, in.y1[k] = 1.2f * y, in.z1[k] = 1.2f * z;
        in.t[k] = in.zBeam[k] = in.flightPerZ[k] = 0.f;
      }
    }
    ExtensionChoices choice[2];
    PlaneHits* planes[2] = {&whole, &byPhi};
    for (int v = 0; v < 2; ++v) {
      ExtensionChoices& c = choice[v];
      c.reserve(std::size_t(in.n));
      for (int i = 0; i < in.n; ++i) {  // each candidate's closest hit, as the extension's first pass gives it
        const float tx = in.x1[i] / in.z1[i], ty = in.y1[i] / in.z1[i];
        c.best[i] = kNoHitScatter, c.bestJ[i] = 0, c.other[i] = kNoHitScatter, c.otherJ[i] = 0;
        for (int j = 0; j < planes[v]->n; ++j) {
          const float dx = tx * (planes[v]->z[j] - in.z1[i]) + in.x1[i] - planes[v]->x[j];
          const float dy = ty * (planes[v]->z[j] - in.z1[i]) + in.y1[i] - planes[v]->y[j];
          if (dx * dx + dy * dy < std::min(c.best[i], kMaxScatter)) c.best[i] = dx * dx + dy * dy, c.bestJ[i] = j;
        }
      }
      shareExtensionHits(in, *planes[v], kMaxScatter, 0.f, c);
    }
    losers += int(choice[1].order.size());
    for (int i = 0; i < in.n; ++i) {
      ASSERT_EQ(choice[0].best[i], choice[1].best[i]) << "candidate " << i;
      if (choice[0].best[i] < kMaxScatter) {
        ASSERT_EQ(choice[0].bestJ[i], choice[1].bestJ[i]) << "candidate " << i;
      }
    }
    for (int j = 0; j < byPhi.n; ++j) ASSERT_EQ(whole.used[j], byPhi.used[j]);
    for (const std::int32_t i : choice[1].order) retaken += choice[1].best[i] < kMaxScatter;
  }
  EXPECT_GT(losers, 500);
  EXPECT_GT(retaken, losers / 4);  // most losers found another hit: the windows were searched
}
