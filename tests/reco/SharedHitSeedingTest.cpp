// Shared-hit seeds (reco/SharedHitSeeding.h) on hand-made inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "reco/Pipeline.h"
#include "tests/BundledSample.h"
#include "tests/EveryBackend.h"
#include "tests/reco/TrackingFixtures.h"
#include "reco/SharedHitSeeding.h"

using namespace velobench;
using namespace velobench::test;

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
  free.collect(kernels(), ev.hits, tracks);
  params.sharedHitSeeds = false;
  EXPECT_EQ(seedFromTrackFirstHits(kernels(), ev.hits, params, free, ws, tracks), 0);
  params.sharedHitSeeds = true;
  EXPECT_EQ(seedFromTrackFirstHits(kernels(), ev.hits, params, free, ws, tracks), 2);
  std::vector<std::vector<std::int32_t>> expected = tracksOf(before);
  for (int line : {1, 2}) expected.push_back({ev.at.at({line, 12}), ev.at.at({line, 11}), ev.at.at({0, 10})});
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tracksOf(tracks), expected);
}

TEST_P(EveryBackend, SharedHitSeedsOpenFromTheTrackWithinTheOpening) {
  // Track A (line 0) leaves its first hit with slopes (0.05, 0.02); line 1 with (0.01, -0.01),
  // 0.04 and 0.03 from A's, line 2 with (-0.02, 0.03), 0.07 and 0.01 from A's.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{11.f, 0.01f, 7.5f, -0.01f}}, {{18.5f, -0.02f, -2.5f, 0.03f}}});
  TrackList base;
  addTrack(base, ev.segment(0, 25, 10));
  for (int line : {1, 2}) {
    addTrack(base, ev.segment(line, 25, 13));
    addTrack(base, ev.segment(line, 10, 0));
  }
  TrackingParameters params;
  SharedHitSeedWorkspace ws;
  FreeHits free;
  for (const auto& [opening, seeded] : std::vector<std::pair<float, std::vector<int>>>{{0.f, {1, 2}}, {0.08f, {1, 2}}, {0.05f, {1}}, {0.02f, {}}}) {
    TrackList tracks = base;
    free.collect(kernels(), ev.hits, tracks);
    params.sharedHitSeedMaxOpening = opening;
    EXPECT_EQ(seedFromTrackFirstHits(kernels(), ev.hits, params, free, ws, tracks), int(seeded.size())) << "opening " << opening;
    std::vector<std::vector<std::int32_t>> expected = tracksOf(base);
    for (int line : seeded) expected.push_back({ev.at.at({line, 12}), ev.at.at({line, 11}), ev.at.at({0, 10})});
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(tracksOf(tracks), expected) << "opening " << opening;
  }
}

TEST_P(EveryBackend, SharedHitSeedsOfTheWindowSearchAreTheSameOnOverlaidEvents) {
  // Bundled events overlaid 4 at a time, tracked without shared-hit seeds; then the seeds of the
  // free hits from both searches: the x windows are bounds the cuts imply, and ties are broken by
  // hit indices, so the tracks must be the same, track for track.
  // With the default opening from the track and with none (the cone of the slope cut alone).
  int seeds = 0, seedsWithoutOpening = 0, windowedEvents = 0;
  for (const float opening : {TrackingParameters{}.sharedHitSeedMaxOpening, 0.f}) {
    onOverlaidEvents(GetParam(), [](TrackingParameters& p) { p.sharedHitSeeds = false; }, [&](const Reconstruction& reco) {
      TrackList all = reco.tracks(), windowed = reco.tracks();
      TrackingParameters params;
      params.sharedHitSeedMaxOpening = opening;
      SharedHitSeedWorkspace ws;
      FreeHits free;
      free.collect(kernels(), reco.hits(), all);
      const int n = seedFromTrackFirstHits(kernels(), reco.hits(), params, free, ws, all);
      params.search = Search::Window;
      free.collect(kernels(), reco.hits(), windowed, true);
      windowedEvents += free.byPlane.byX;
      EXPECT_EQ(seedFromTrackFirstHits(kernels(), reco.hits(), params, free, ws, windowed), n);
      EXPECT_EQ(all.hits, windowed.hits);
      EXPECT_EQ(all.scatter, windowed.scatter);
      (opening > 0.f ? seeds : seedsWithoutOpening) += n;
    });
  }
  EXPECT_GT(seeds, 50);  // enough seeds for the comparison to mean something
  EXPECT_GT(seedsWithoutOpening, seeds);  // and the opening took some
  EXPECT_GT(windowedEvents, 3);  // and the windows were used
}

TEST_P(EveryBackend, SharedHitSeedsFindEachTracksFirstSegmentAsAScanOfEveryHitWould) {
  // The first hit (least z, the earliest of equals) and the second (least z more than 1 mm above
  // it) are looked for from a track's end back, which holds because a track's planes never
  // increase along its hits: both asserted here on overlaid events, where some tracks end on the
  // higher of their last plane's hits, so that the search must look past the last hit.
  int tracksSeen = 0, lastNotLowest = 0;
  onOverlaidEvents(GetParam(), [](TrackingParameters& p) { p.sharedHitSeeds = false; }, [&](const Reconstruction& reco) {
    const EventHits& hits = reco.hits();
    TrackList tracks = reco.tracks();
    for (std::size_t t = 0; t < tracks.size(); ++t)
      for (auto k = tracks.offset[t] + 1; k < tracks.offset[t + 1]; ++k)
        ASSERT_LE(planeOfModule(hits.module[tracks.hits[k]]), planeOfModule(hits.module[tracks.hits[k - 1]])) << "track " << t;
    const std::size_t found = tracks.size();
    SharedHitSeedWorkspace ws;
    FreeHits free;
    free.collect(kernels(), hits, tracks);
    seedFromTrackFirstHits(kernels(), hits, TrackingParameters{}, free, ws, tracks);
    ASSERT_GE(ws.firstHit.size(), found);
    for (std::size_t t = 0; t < found; ++t) {
      const auto begin = tracks.offset[t], end = tracks.offset[t + 1];
      std::int32_t first = tracks.hits[begin], second = -1;
      for (auto k = begin; k < end; ++k)
        if (hits.z[tracks.hits[k]] < hits.z[first]) first = tracks.hits[k];
      for (auto k = begin; k < end; ++k) {
        const std::int32_t h = tracks.hits[k];
        if (hits.z[h] > hits.z[first] + 1.f && (second < 0 || hits.z[h] < hits.z[second])) second = h;
      }
      ASSERT_EQ(ws.firstHit[t], first) << "track " << t;
      if (second < 0) {
        EXPECT_TRUE(std::isnan(ws.firstTx[t]) && std::isnan(ws.firstTy[t])) << "track " << t;
      } else {
        const float dz = hits.z[second] - hits.z[first];
        EXPECT_EQ(ws.firstTx[t], (hits.x[second] - hits.x[first]) / dz) << "track " << t;
        EXPECT_EQ(ws.firstTy[t], (hits.y[second] - hits.y[first]) / dz) << "track " << t;
      }
      lastNotLowest += first != tracks.hits[end - 1];
      ++tracksSeen;
    }
  });
  EXPECT_GT(tracksSeen, 1000);
  EXPECT_GT(lastNotLowest, 0);
}
