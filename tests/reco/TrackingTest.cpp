// The tracking's decisions on small hand-made inputs: best-first seeding and its retry rounds,
// and the extension giving each hit to one candidate.
#include <gtest/gtest.h>

#include "tests/EveryBackend.h"
#include "tests/reco/TrackingFixtures.h"

using namespace velobench;
using namespace velobench::test;

// Two P1 hits want the same (P0, P2) pair: b (listed first, so a first-come rule would give it
// the hits) has scatter 0.01 mm^2 with it, a lies exactly on its line. Best first, a takes it;
// b then takes its second-best triplet (scatter 0.04 mm^2) in the second round.
TEST_P(EveryBackend, SeedsAreTakenBestFirstAndRefusedOnesRetry) {
  const std::vector<Hit> p0 = {{10.f, 0.f, 100.f, 100}, {10.f, 0.3f, 100.f, 101}};
  const std::vector<Hit> p1 = {{7.5f, 0.05f, 75.f, 200}, {7.5f, 0.f, 75.f, 201}};
  const std::vector<Hit> p2 = {{5.f, 0.f, 50.f, 300}, {5.2f, -0.2f, 50.f, 301}};
  const SeedRun one = seedTriple(tracker(), 3, 1, p0, p1, p2);
  EXPECT_EQ(one.seeds, (std::vector<std::vector<std::int32_t>>{{100, 201, 300}}));
  EXPECT_EQ(one.left1, 1);  // b is still free
  const SeedRun two = seedTriple(tracker(), 3, 2, p0, p1, p2);
  EXPECT_EQ(two.seeds, (std::vector<std::vector<std::int32_t>>{{100, 201, 300}, {101, 200, 301}}));
  EXPECT_EQ(two.left0 + two.left1 + two.left2, 0);  // every used hit compressed away
}

// The P1 hit b has a's P0 hit as its nearest in phi (N = 1) and no triplet with it. Once a's seed
// has taken that hit, a second round gives b its own P0 hit as nearest: a displaced track found.
TEST_P(EveryBackend, ASecondSeedingRoundTestsTheNextNearestHitsOnceTheNearestAreUsed) {
  const std::vector<Hit> p0 = {{10.f, 0.f, 100.f, 100}, {10.f, 2.f, 100.f, 101}};
  const std::vector<Hit> p1 = {{7.5f, 0.f, 75.f, 200}, {7.5f, 0.5f, 75.f, 201}};
  const std::vector<Hit> p2 = {{5.f, 0.f, 50.f, 300}, {5.f, -1.f, 50.f, 301}};
  EXPECT_EQ(seedTriple(tracker(), 1, 1, p0, p1, p2).seeds, (std::vector<std::vector<std::int32_t>>{{100, 200, 300}}));
  EXPECT_EQ(seedTriple(tracker(), 1, 2, p0, p1, p2).seeds,
            (std::vector<std::vector<std::int32_t>>{{100, 200, 300}, {101, 201, 301}}));
}

// Two candidates want the same hit: b (listed first, so a first-come rule would give it the
// hit) passes 0.1 mm from it, a exactly through it. a takes it; b takes the next closest free
// hit, 0.2 mm from its line (0.04 mm^2, under the cut), rather than sharing a's.
TEST_P(EveryBackend, ExtensionGivesEachHitToTheClosestCandidate) {
  TrackingWorkspace ws;
  TrackingParameters params;
  Candidates in, next;
  in.reserve(2);
  next.n = 0;
  in.n = 2;
  const float x0[2] = {10.1f, 10.f};  // b, a: both along z at y = 0, from z = 100 to 75
  for (int i = 0; i < 2; ++i) {
    in.x0[i] = in.x1[i] = x0[i];
    in.y0[i] = in.y1[i] = 0.f;
    in.z0[i] = 100.f;
    in.z1[i] = 75.f;
    in.scatter[i] = 0.f;
    in.nHits[i] = 3;
    in.skipped[i] = 0;
    in.track[i] = ws.pool.add();
  }
  PlaneHits plane;
  fillPlane(plane, {{10.f, 0.f, 50.f, 400}, {10.3f, 0.f, 50.f, 401}});
  tracker().extendCore(in, plane, params, ws, next);
  ASSERT_EQ(next.n, 2);
  EXPECT_EQ(ws.pool.row(in.track[0])[3], 401);  // b
  EXPECT_EQ(ws.pool.row(in.track[1])[3], 400);  // a
  EXPECT_EQ(plane.n, 0);                        // both hits used, compressed away
}
