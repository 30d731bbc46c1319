// Joining of split tracks and the extension of track ends (reco/TrackMerging.h).
#include <gtest/gtest.h>

#include "tests/EveryBackend.h"
#include "tests/reco/TrackingFixtures.h"
#include "reco/TrackMerging.h"

using namespace velobench;
using namespace velobench::test;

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
