// Joining of split tracks and the extension of track ends (reco/TrackMerging.h).
#include <gtest/gtest.h>

#include "reco/Pipeline.h"
#include "reco/TrackMerging.h"
#include "reco/TrackTime.h"
#include "tests/BundledSample.h"
#include "tests/EveryBackend.h"
#include "tests/reco/TrackingFixtures.h"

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

TEST(TrackMerging, JoinsTheSameSegmentsHoweverManyTracksSetTheSlopeBins) {
  // Segments split between planes 18 and 17, each pair meeting at the gap's middle with slopes
  // 0.0035 apart (the cut is 0.004): on either side of 0.064, a bin edge for every number of
  // bins; steeper than the bins span (0.3, -0.4), in the end bins; and near 0. Beside them,
  // segments of no partner: at plane 17 with the same slopes 5 mm away (the distance cut), and
  // 0, 300 or 1,500 far away above, so that the joining sorts into 8, 16 and 64 slope bins.
  const float zMiddle = 25.f * 17.5f, dtx = 0.0035f;
  const std::vector<float> slopes = {0.062f, 0.3f, -0.4f, 0.f};
  for (int fillers : {0, 300, 1500}) {
    std::vector<std::array<float, 4>> lines;
    for (float t : slopes) {
      lines.push_back({1.f, t, 2.f, 0.01f});                                  // the upper segment's line
      lines.push_back({1.f + t * zMiddle - (t + dtx) * zMiddle, t + dtx, 2.f, 0.01f});  // the lower's
      lines.push_back({6.f + t * zMiddle - (t + dtx) * zMiddle, t + dtx, 2.f, 0.01f});  // 5 mm away
    }
    for (int f = 0; f < fillers; ++f) lines.push_back({-40.f + 0.05f * float(f), 0.f, 30.f, 0.f});
    const LineEvent ev(lines);
    TrackList tracks;
    std::vector<std::vector<std::int32_t>> expected;
    for (int k = 0; k < int(slopes.size()); ++k) {
      addTrack(tracks, ev.segment(3 * k, 25, 18));
      addTrack(tracks, ev.segment(3 * k + 1, 17, 10));
      addTrack(tracks, ev.segment(3 * k + 2, 17, 10));
      auto joined = ev.segment(3 * k, 25, 18);
      const auto lower = ev.segment(3 * k + 1, 17, 10);
      joined.insert(joined.end(), lower.begin(), lower.end());
      expected.push_back(joined);
      expected.push_back(ev.segment(3 * k + 2, 17, 10));
    }
    for (int f = 0; f < fillers; ++f) {
      addTrack(tracks, ev.segment(3 * int(slopes.size()) + f, 25, 20));
      expected.push_back(ev.segment(3 * int(slopes.size()) + f, 25, 20));
    }
    std::sort(expected.begin(), expected.end());
    MergeWorkspace ws;
    EXPECT_EQ(mergeSplitTracks(ev.hits, TrackingParameters{}, ws, tracks), int(slopes.size())) << fillers << " fillers";
    EXPECT_EQ(tracksOf(tracks), expected) << fillers << " fillers";
  }
}

TEST(TrackList, AppendFromCopiesARunOfTracksWithTheirOffsetsAndScatters) {
  TrackList in;
  for (const auto& hits : std::vector<std::vector<std::int32_t>>{{1, 2, 3}, {4, 5}, {6, 7, 8, 9}, {10}}) addTrack(in, hits);
  in.scatter = {0.5f, 1.5f, 2.5f, 3.5f};
  TrackList out;
  addTrack(out, {20, 21});
  out.scatter[0] = 9.f;
  out.appendFrom(in, 1, 3);
  out.appendFrom(in, 2, 2);  // an empty run
  EXPECT_EQ(out.offset, (std::vector<std::uint32_t>{0, 2, 4, 8}));
  EXPECT_EQ(out.hits, (std::vector<std::int32_t>{20, 21, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(out.scatter, (std::vector<float>{9.f, 1.5f, 2.5f}));
}

TEST(TrackMerging, KeepsTheOrderOfTheTracksAndAJoinedTrackSumsTheScatters) {
  // Line 0 split at plane 18/17 and joined; the others are left as they were, in their order,
  // the joined track where its upstream segment was.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{-3.f, -0.04f, 2.f, 0.01f}}, {{4.f, 0.01f, -6.f, 0.f}}});
  TrackList tracks;
  addTrack(tracks, ev.segment(1, 25, 20));
  addTrack(tracks, ev.segment(0, 25, 18));
  addTrack(tracks, ev.segment(2, 24, 15));
  addTrack(tracks, ev.segment(0, 17, 10));
  addTrack(tracks, ev.segment(1, 12, 5));
  tracks.scatter = {1.f, 2.f, 3.f, 4.f, 5.f};
  TrackingParameters params;
  MergeWorkspace ws;
  ASSERT_EQ(mergeSplitTracks(ev.hits, params, ws, tracks), 1);
  ASSERT_EQ(tracks.size(), 4u);
  auto joined = ev.segment(0, 25, 18);
  for (std::int32_t h : ev.segment(0, 17, 10)) joined.push_back(h);
  const std::vector<std::vector<std::int32_t>> expected{ev.segment(1, 25, 20), joined, ev.segment(2, 24, 15), ev.segment(1, 12, 5)};
  for (std::size_t t = 0; t < expected.size(); ++t)
    EXPECT_EQ(std::vector<std::int32_t>(tracks.hits.begin() + tracks.offset[t], tracks.hits.begin() + tracks.offset[t + 1]), expected[t]) << t;
  EXPECT_EQ(tracks.scatter, (std::vector<float>{1.f, 6.f, 3.f, 5.f}));
}

TEST(TrackMerging, WithHitTimesSegmentsJoinOnlyWithinTheTimeWindow) {
  // Lines 0 and 1 each split at plane 18/17, every hit at the beam time of its particle plus its
  // flight (reco/TrackTime.h); line 1's downstream segment 0.5 ns late: with the 0.1 ns window
  // line 0 is joined and line 1 is not; with the window 0 (no times) both are.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{-3.f, -0.04f, 2.f, 0.01f}}});
  EventHits hits = ev.hits;
  hits.t.resize(hits.size());
  for (int line = 0; line < 2; ++line)
    for (int p = 0; p < kNumPlanes; ++p) {
      const std::int32_t h = ev.at.at({line, p});
      const float tx = line ? -0.04f : 0.05f, ty = line ? 0.01f : 0.02f;
      const TrackTime frame{beamZ(hits.x[h], hits.y[h], hits.z[h], tx, ty), flightPerZ(tx, ty), 0.f};
      hits.t[h] = 1.f + std::abs(hits.z[h] - frame.zBeam) * frame.flightPerZ + (line == 1 && p <= 17 ? 0.5f : 0.f);
    }
  auto segments = [&] {
    TrackList tracks;
    for (int line = 0; line < 2; ++line) {
      addTrack(tracks, ev.segment(line, 25, 18));
      addTrack(tracks, ev.segment(line, 17, 10));
    }
    return tracks;
  };
  TrackingParameters params;
  params.timeWindow = 0.1f;
  MergeWorkspace ws;
  TrackList timed = segments();
  EXPECT_EQ(mergeSplitTracks(hits, params, ws, timed), 1);
  auto expected = std::vector<std::vector<std::int32_t>>{ev.segment(0, 25, 10), ev.segment(1, 25, 18), ev.segment(1, 17, 10)};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tracksOf(timed), expected);
  params.timeWindow = 0.f;
  TrackList untimed = segments();
  EXPECT_EQ(mergeSplitTracks(hits, params, ws, untimed), 2);
}

TEST(TrackMerging, SegmentsWhoseSlopesFallInNeighbouringBinsAreJoined) {
  // The heads are binned by slope (bins 2 x 0.004 wide, edges at multiples of 0.008). Three pairs
  // of lines meet at the middle of the gap between planes 18 and 17: the upstream segment's slope
  // 0.0062 and the downstream's 0.0098 (0.0036 apart, the head in the bin above): joined; 0.0021
  // and -0.0015 (the bin below): joined; -0.0049 and -0.0090 (0.0041 apart): not joined.
  constexpr float zGap = 25.f * 17.5f;
  auto through = [&](float x, float tx, float y) { return std::array<float, 4>{x - tx * zGap, tx, y, 0.f}; };
  const LineEvent ev({through(5.f, 0.0062f, 0.f), through(5.f, 0.0098f, 0.f), through(-5.f, 0.0021f, 10.f), through(-5.f, -0.0015f, 10.f),
                      through(3.f, -0.0049f, -10.f), through(3.f, -0.0090f, -10.f)});
  TrackList tracks;
  for (int line = 0; line < 6; line += 2) {
    addTrack(tracks, ev.segment(line, 25, 18));
    addTrack(tracks, ev.segment(line + 1, 17, 10));
  }
  TrackingParameters params;
  MergeWorkspace ws;
  EXPECT_EQ(mergeSplitTracks(ev.hits, params, ws, tracks), 2);
  auto joined = [&](int line) {
    auto hits = ev.segment(line, 25, 18);
    for (std::int32_t h : ev.segment(line + 1, 17, 10)) hits.push_back(h);
    return hits;
  };
  auto expected = std::vector<std::vector<std::int32_t>>{joined(0), joined(2), ev.segment(4, 25, 18), ev.segment(5, 17, 10)};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(tracksOf(tracks), expected);
}

TEST_P(EveryBackend, TrackEndsGrowTheSameWithTheHitsInXOrder) {
  // Bundled events overlaid 4 at a time, tracked without the end extension; then the ends grown
  // over the takeable hits in hit order (whole planes) and in x order (--search window: the x
  // range within reach of the line): the ranges hold every hit the cut can take, so the tracks
  // must be the same.
  int added = 0, xOrdered = 0;
  onOverlaidEvents(GetParam(), [](TrackingParameters& p) { p.extendEnds = false; }, [&](const Reconstruction& reco) {
    for (bool lowZ : {false, true}) {  // the high-z ends alone, and both
      TrackList inHitOrder = reco.tracks(), inXOrder = reco.tracks();
      TrackingParameters params;
      params.extendLowZEnds = lowZ;
      MergeWorkspace ws;
      params.search = Search::All;
      const int n = extendTrackEnds(kernels(), reco.hits(), params, ws, inHitOrder);
      params.search = Search::Window;
      EXPECT_EQ(extendTrackEnds(kernels(), reco.hits(), params, ws, inXOrder), n);
      xOrdered += ws.takeable.byX;
      EXPECT_EQ(inHitOrder.hits, inXOrder.hits);
      added += n;
    }
  });
  EXPECT_GT(added, 100);   // enough hits for the comparison to mean something
  EXPECT_GT(xOrdered, 3);  // and the x order was used
}

TEST_P(EveryBackend, TrackEndsGrowBothWaysAndDissolveTheThreeHitTrackTheyTakeFrom) {
  // Line 0 is found from plane 20 to 10 only; a 3-hit track holds its plane-23 hit with two
  // hits of line 1. The high-z end grows to the last plane, taking that hit on the way; with
  // --extend-low-z-ends the low-z end grows to the first plane too.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{-8.f, -0.03f, 6.f, 0.01f}}});
  const auto found = [&] {
    TrackList tracks;
    addTrack(tracks, ev.segment(0, 20, 10));
    addTrack(tracks, {ev.at.at({0, 23}), ev.at.at({1, 22}), ev.at.at({1, 21})});
    return tracks;
  };
  TrackingParameters params;
  MergeWorkspace ws;
  params.extendEnds = false;
  TrackList tracks = found();
  EXPECT_EQ(extendTrackEnds(kernels(), ev.hits, params, ws, tracks), 0);
  EXPECT_EQ(tracks.size(), 2u);
  params.extendEnds = true;
  ASSERT_FALSE(params.extendLowZEnds);  // the default
  tracks = found();
  EXPECT_EQ(extendTrackEnds(kernels(), ev.hits, params, ws, tracks), 5);
  EXPECT_EQ(tracksOf(tracks), (std::vector<std::vector<std::int32_t>>{ev.segment(0, 25, 10)}));
  params.extendLowZEnds = true;
  tracks = found();
  EXPECT_EQ(extendTrackEnds(kernels(), ev.hits, params, ws, tracks), 15);
  EXPECT_EQ(tracksOf(tracks), (std::vector<std::vector<std::int32_t>>{ev.segment(0, 25, 0)}));
}

TEST_P(EveryBackend, ThreeHitTracksGrowAfterTheLongerOnesAndDissolveAWorseThreeHitTrackTheyTakeFrom) {
  // Line 0's 3-hit track (planes 20 to 18) grows to the last plane over free hits. Line 1's
  // (planes 20 to 18) meets its plane-21 hit, moved 0.05 mm off the line (a squared distance of
  // 0.0025 mm^2), held by a 3-hit fake with two hits of line 0's low planes: a fake whose triplet
  // fits worse (scatter 0.05 mm^2) is dissolved and line 1 reaches plane 25 through its hit; one
  // that fits better (1e-4 mm^2) keeps it, and line 1 grows past that plane. Before 3-hit tracks
  // grew, nothing was added here.
  const LineEvent ev({{{1.f, 0.05f, 0.f, 0.02f}}, {{-8.f, -0.03f, 6.f, 0.01f}}});
  EventHits hits = ev.hits;
  hits.x[ev.at.at({1, 21})] += 0.05f;
  for (float fakeScatter : {0.05f, 1e-4f}) {
    TrackList tracks;
    addTrack(tracks, ev.segment(1, 20, 18));
    addTrack(tracks, {ev.at.at({1, 21}), ev.at.at({0, 5}), ev.at.at({0, 4})});
    addTrack(tracks, ev.segment(0, 20, 18));
    tracks.scatter[1] = fakeScatter;
    TrackingParameters params;
    MergeWorkspace ws;
    const bool dissolved = fakeScatter > 0.01f;
    EXPECT_EQ(extendTrackEnds(kernels(), hits, params, ws, tracks), dissolved ? 10 : 9) << fakeScatter;
    std::vector<std::vector<std::int32_t>> expected{ev.segment(0, 25, 18)};
    if (dissolved) {
      expected.push_back(ev.segment(1, 25, 18));
    } else {
      auto line1 = ev.segment(1, 25, 22);
      for (std::int32_t h : ev.segment(1, 20, 18)) line1.push_back(h);
      expected.push_back(line1);
      expected.push_back({ev.at.at({1, 21}), ev.at.at({0, 5}), ev.at.at({0, 4})});
    }
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(tracksOf(tracks), expected) << fakeScatter;
  }
}
