// The tracking's decisions on small hand-made inputs: best-first seeding, joining of split
// tracks, and the loss breakdown of the validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "validation/LossBreakdown.h"
#include "reco/TrackingContainers.h"
#include "reco/OverlapSeeding.h"
#include "reco/SharedHitSeeding.h"
#include "reco/TrackMerging.h"
#include "tests/EveryBackend.h"

using namespace velobench;

namespace {
struct Hit {
  float x, y, z;
  std::int32_t id;
};
void fillPlane(PlaneHits& p, const std::vector<Hit>& hits) {
  p.reserve(hits.size());
  p.n = static_cast<int>(hits.size());
  for (int i = 0; i < p.n; ++i) {
    p.x[i] = hits[i].x;
    p.y[i] = hits[i].y;
    p.z[i] = hits[i].z;
    p.phi[i] = std::atan2(hits[i].y, hits[i].x);
    p.hit[i] = hits[i].id;
    p.module[i] = 0;
    p.used[i] = 0;
  }
}
std::vector<std::vector<std::int32_t>> seedsOf(TrackingWorkspace& ws, const Candidates& c) {
  std::vector<std::vector<std::int32_t>> out;
  for (int i = 0; i < c.n; ++i) {
    const std::int32_t* row = ws.pool.row(c.track[i]);
    out.push_back({row[0], row[1], row[2]});
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

namespace {
// Seeds of one plane triple on the backend under test, and the hits each plane has left.
struct SeedRun {
  std::vector<std::vector<std::int32_t>> seeds;
  int left0, left1, left2;
};
SeedRun seedTriple(const TrackingBackend& tracker, int candidates, int rounds, const std::vector<Hit>& p0, const std::vector<Hit>& p1,
                   const std::vector<Hit>& p2) {
  TrackingWorkspace ws;
  TrackingParameters params;
  params.seedingRounds = rounds;
  PlaneHits a, b, c;
  fillPlane(a, p0);
  fillPlane(b, p1);
  fillPlane(c, p2);
  Candidates out;
  out.n = 0;
  tracker.seedCore(candidates, a, b, c, params, ws, out);
  return {seedsOf(ws, out), a.n, b.n, c.n};
}
}  // namespace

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

namespace {
// Hits on straight lines, one per plane, pushed in plane order (module 2p, z = 25 p mm).
struct LineEvent {
  EventHits hits;
  std::map<std::pair<int, int>, std::int32_t> at;  // (line, plane) -> hit
  LineEvent(const std::vector<std::array<float, 4>>& lines) {  // x0, tx, y0, ty
    for (int p = 0; p < kNumPlanes; ++p) {
      hits.planePrefix[p] = static_cast<std::uint32_t>(hits.size());
      for (int l = 0; l < int(lines.size()); ++l) {
        const float z = 25.f * p;
        at[{l, p}] = static_cast<std::int32_t>(hits.size());
        hits.push(lines[l][0] + lines[l][1] * z, lines[l][2] + lines[l][3] * z, z, static_cast<std::int32_t>(hits.size()), 2 * p);
      }
    }
    hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(hits.size());
  }
  // The hits of a line from plane `first` down to plane `last` (traversal order).
  std::vector<std::int32_t> segment(int line, int first, int last) const {
    std::vector<std::int32_t> out;
    for (int p = first; p >= last; --p) out.push_back(at.at({line, p}));
    return out;
  }
};
void addTrack(TrackList& t, const std::vector<std::int32_t>& hits) {
  t.hits.insert(t.hits.end(), hits.begin(), hits.end());
  t.offset.push_back(static_cast<std::uint32_t>(t.hits.size()));
  t.scatter.push_back(0.f);
}
std::vector<std::vector<std::int32_t>> tracksOf(const TrackList& t) {
  std::vector<std::vector<std::int32_t>> out;
  for (std::size_t i = 0; i < t.size(); ++i) out.emplace_back(t.hits.begin() + t.offset[i], t.hits.begin() + t.offset[i + 1]);
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(TrackMerging, JoinsTheSegmentsOfOneLineAndNothingElse) {
  // Line 0 split at plane 18/17; line 1 starts at plane 17 where line 0's first part ends but
  // with a slope 0.03 away; line 2's segments leave plane 11 without hits (a gap, not joined
  // at the default of adjacent planes only).
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{1.f, 0.08f, 0.f, 0.02f}}, {{-3.f, -0.04f, 2.f, 0.01f}}});
  TrackList tracks;
  addTrack(tracks, ev.segment(0, 25, 18));
  addTrack(tracks, ev.segment(0, 17, 10));
  addTrack(tracks, ev.segment(1, 17, 12));
  addTrack(tracks, ev.segment(2, 20, 12));
  addTrack(tracks, ev.segment(2, 10, 5));
  const auto before = tracksOf(tracks);
  TrackingParameters params;
  MergeWorkspace ws;
  EXPECT_EQ(mergeSplitTracks(ev.hits, params, ws, tracks), 1);
  const auto joined = ev.segment(0, 25, 10);
  auto expected = std::vector<std::vector<std::int32_t>>{joined, ev.segment(1, 17, 12), ev.segment(2, 20, 12), ev.segment(2, 10, 5)};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tracksOf(tracks), expected);

  // One empty plane between the segments is joined once the gap is allowed.
  params.mergeMaxPlaneGap = 1;
  EXPECT_EQ(mergeSplitTracks(ev.hits, params, ws, tracks), 1);
  EXPECT_EQ(tracks.size(), 3u);

  // Off: the paper's algorithm alone.
  TrackList again;
  for (const auto& t : before) addTrack(again, t);
  params.mergeSegments = false;
  EXPECT_EQ(mergeSplitTracks(ev.hits, params, ws, again), 0);
  EXPECT_EQ(tracksOf(again), before);
}

namespace {
// Clusters at z = 10 m mm of module m; each particle lists the modules it crosses.
Truth truthFromModules(const std::vector<std::vector<int>>& modulesOfParticle) {
  std::vector<std::pair<int, int>> byModule;  // (module, particle)
  for (int p = 0; p < int(modulesOfParticle.size()); ++p)
    for (int m : modulesOfParticle[p]) byModule.push_back({m, p});
  std::sort(byModule.begin(), byModule.end());
  Truth t;
  t.particles.resize(modulesOfParticle.size());
  for (auto& p : t.particles) {
    p.pid = 211;
    p.eta = 3.f;
    p.flags = kIsLong | kHasVelo;
  }
  auto& c = t.clusters;
  std::fill(c.modulePrefix.begin(), c.modulePrefix.end(), 0u);
  for (std::size_t i = 0; i < byModule.size(); ++i) {
    const auto [m, p] = byModule[i];
    c.x.push_back(float(p));
    c.y.push_back(0.f);
    c.z.push_back(10.f * m);
    t.particles[p].clusters.push_back(static_cast<std::uint32_t>(i));
    for (int k = m + 1; k <= kNumModules; ++k) ++c.modulePrefix[k];
  }
  return t;
}
std::vector<std::int32_t> clustersOf(const Truth& t, int particle, int from, int count) {
  auto cl = t.particles[particle].clusters;  // in module order, i.e. z order
  return std::vector<std::int32_t>(cl.begin() + from, cl.begin() + from + count);
}
}  // namespace

TEST(LossBreakdown, SortsEachLossIntoItsCause) {
  const Truth t = truthFromModules({
      {0, 2, 4, 6, 8, 10, 12, 14, 16, 18},  // 0: split in two tracks along z
      {0, 2, 4, 6, 8, 10, 12, 14, 16, 18},  // 1: found twice, the second track inside the first
      {0, 4, 8},                            // 2: no three consecutive planes: missed, no seed
      {0, 2, 4, 6, 8, 10},                  // 3: found without its last (highest z) cluster
  });
  const std::vector<std::vector<std::int32_t>> tracks = {
      clustersOf(t, 0, 0, 5), clustersOf(t, 0, 5, 5), clustersOf(t, 1, 0, 10), clustersOf(t, 1, 0, 6), clustersOf(t, 3, 0, 5),
      {clustersOf(t, 0, 0, 1)[0], clustersOf(t, 1, 1, 1)[0], clustersOf(t, 2, 2, 1)[0]},  // a fake of 3 hits
  };
  LossAnalyser a;
  a.addEvent(t, tracks);
  const LossBreakdown& b = a.result();
  EXPECT_EQ(b.clonesSplit, 1u);
  EXPECT_EQ(b.clonesSharingHits, 1u);
  EXPECT_EQ(b.clonesParallel, 0u);
  EXPECT_EQ(b.missed, 1u);
  EXPECT_EQ(b.missedNoSeed, 1u);
  EXPECT_EQ(b.lastHitLost, 2u);  // particle 3, and particle 0 whose best track is one half
  EXPECT_EQ(b.lastHitOther, 1u);
  EXPECT_EQ(b.lastHitTaken, 1u);
  EXPECT_EQ(b.fakesByHits[0], 1u);
}

TEST_P(EveryBackend, TrackEndsGrowBothWaysAndDissolveTheThreeHitTrackTheyTakeFrom) {
  // Line 0 is found from plane 20 to 10 only; a 3-hit track holds its plane-23 hit with two
  // hits of line 1. Both ends grow to the first and last planes, taking that hit on the way.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{-8.f, -0.03f, 6.f, 0.01f}}});
  TrackList tracks;
  addTrack(tracks, ev.segment(0, 20, 10));
  addTrack(tracks, {ev.at.at({0, 23}), ev.at.at({1, 22}), ev.at.at({1, 21})});
  TrackingParameters params;
  params.extendEnds = false;
  MergeWorkspace ws;
  EXPECT_EQ(extendTrackEnds(kernels(), ev.hits, params, ws, tracks), 0);
  EXPECT_EQ(tracks.size(), 2u);
  params.extendEnds = true;
  EXPECT_EQ(extendTrackEnds(kernels(), ev.hits, params, ws, tracks), 15);
  EXPECT_EQ(tracksOf(tracks), (std::vector<std::vector<std::int32_t>>{ev.segment(0, 25, 0)}));
}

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
  free.collect(hits, tracks);
  params.overlapSeeds = false;
  EXPECT_EQ(seedOverlapPairs(kernels(), hits, params, free, ws, tracks), 0);
  params.overlapSeeds = true;
  EXPECT_EQ(seedOverlapPairs(kernels(), hits, params, free, ws, tracks), 1);
  ASSERT_EQ(tracks.size(), 2u);
  const std::vector<std::int32_t> expected = {hitAt(22, 1.f + 0.01f * 275.f), hitAt(21, 1.f + 0.01f * 262.5f), hitAt(20, 1.f + 0.01f * 250.f)};
  EXPECT_EQ(std::vector<std::int32_t>(tracks.hits.begin() + tracks.offset[1], tracks.hits.end()), expected);
}

TEST_P(EveryBackend, SharedHitSeedsPairFreeHitsWithTheFirstHitOfATrack) {
  // Lines 1 and 2 leave the first (lowest z) hit of track A, line 0 from plane 25 to 10, and
  // only their hits in planes 12 and 11 are free: each becomes a 3-hit track ending on A's hit.
  // Line 3 leaves a middle hit of A (plane 15), free in planes 17 and 16: not a vertex, no seed.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{11.f, 0.01f, 7.5f, -0.01f}}, {{18.5f, -0.02f, -2.5f, 0.03f}}, {{31.f, -0.03f, 7.5f, 0.f}}});
  TrackList tracks;
  addTrack(tracks, ev.segment(0, 25, 10));
  for (int line : {1, 2}) {
    addTrack(tracks, ev.segment(line, 25, 13));
    addTrack(tracks, ev.segment(line, 10, 0));
  }
  addTrack(tracks, ev.segment(3, 25, 18));
  addTrack(tracks, ev.segment(3, 15, 0));
  const TrackList before = tracks;
  TrackingParameters params;
  SharedHitSeedWorkspace ws;
  FreeHits free;
  free.collect(ev.hits, tracks);
  params.sharedHitSeeds = false;
  EXPECT_EQ(seedFromTrackFirstHits(ev.hits, params, free, ws, tracks), 0);
  params.sharedHitSeeds = true;
  EXPECT_EQ(seedFromTrackFirstHits(ev.hits, params, free, ws, tracks), 2);
  std::vector<std::vector<std::int32_t>> expected = tracksOf(before);
  for (int line : {1, 2}) expected.push_back({ev.at.at({line, 12}), ev.at.at({line, 11}), ev.at.at({0, 10})});
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tracksOf(tracks), expected);
}
