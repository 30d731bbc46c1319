// The Search by Pair baseline on hand-made events: straight lines through the 26 planes
// (z = 25 mm x plane, one module per plane), with hits removed, shared or moved.
#include "reco/SearchByPair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

using namespace velobench;

namespace {

// x = x0 + tx z, y = y0 + ty z.
struct Line {
  float x0, tx, y0, ty;
};

struct HandEvent {
  EventHits hits;
  std::vector<int> lineOf;  // per hit, the line it lies on (-1: noise)
  // Every line in every plane unless skip(line, plane).
  HandEvent(const std::vector<Line>& lines, std::function<bool(int, int)> skip = [](int, int) { return false; }) {
    for (int p = 0; p < kNumPlanes; ++p) {
      hits.planePrefix[p] = static_cast<std::uint32_t>(hits.size());
      for (int l = 0; l < int(lines.size()); ++l) {
        if (skip(l, p)) continue;
        const float z = 25.f * p;
        hits.push(lines[l].x0 + lines[l].tx * z, lines[l].y0 + lines[l].ty * z, z, static_cast<std::int32_t>(hits.size()), 2 * p);
        lineOf.push_back(l);
      }
    }
    hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(hits.size());
    for (std::size_t i = 0; i < hits.size(); ++i) hits.phi.push_back(std::atan2(hits.y[i], hits.x[i]));
  }
  std::vector<std::vector<std::int32_t>> tracks(const TrackingParameters& p = TrackingParameters{}) const {
    SearchByPairWorkspace ws;
    TrackList out;
    searchByPair(hits, p, ws, out);
    std::vector<std::vector<std::int32_t>> t;
    for (std::size_t i = 0; i < out.size(); ++i) {
      t.emplace_back(out.hits.begin() + out.offset[i], out.hits.begin() + out.offset[i + 1]);
      std::sort(t.back().begin(), t.back().end());
    }
    return t;
  }
  std::vector<std::int32_t> hitsOfLine(int line) const {
    std::vector<std::int32_t> out;
    for (std::size_t i = 0; i < lineOf.size(); ++i)
      if (lineOf[i] == line) out.push_back(static_cast<std::int32_t>(i));
    return out;
  }
};

// Prompt: from the beam line at z = -100 mm, flying forward.
constexpr Line kPrompt{5.0f, 0.05f, 3.0f, 0.03f};

TrackingParameters fast() {
  TrackingParameters p;
  applyTrackerConfiguration(Tracker::SbpFast, p);
  return p;
}

}  // namespace

TEST(SearchByPair, StraightTrack) {
  const HandEvent ev({kPrompt});
  const auto t = ev.tracks();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0], ev.hitsOfLine(0));  // every plane's hit, nothing else
  EXPECT_EQ(HandEvent({kPrompt}).tracks(fast()).size(), 1u);
}

TEST(SearchByPair, MissingModules) {
  // One plane without its hit: the extension steps over it.
  const HandEvent one({kPrompt}, [](int, int p) { return p == 12; });
  auto t = one.tracks();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].size(), 25u);
  // Three in a row end the search: the line comes out in two pieces.
  const HandEvent three({kPrompt}, [](int, int p) { return p >= 11 && p <= 13; });
  t = three.tracks();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].size() + t[1].size(), 23u);
}

TEST(SearchByPair, DisplacedTrackAndThePhiWindow) {
  // Far from the beam, its phi turns by about 6 degrees a plane: inside sbp-best's 20 degree
  // window, outside sbp-fast's 3 (the beam cut off, to see the window alone).
  const Line displaced{10.f, 0.0f, -20.f, 0.1f};
  const HandEvent ev({displaced}, [](int, int p) { return p > 8; });
  const auto best = ev.tracks();
  ASSERT_EQ(best.size(), 1u);
  EXPECT_EQ(best[0], ev.hitsOfLine(0));
  TrackingParameters f = fast();
  f.sbpMaxR2Beam = 0;
  EXPECT_TRUE(ev.tracks(f).empty());
  // The beam cut of sbp-fast drops it as well: it passes 10 mm from the beam axis.
  f = fast();
  f.sbpPhiWindow = 20;
  EXPECT_TRUE(ev.tracks(f).empty());
  // A track whose phi jumps by more than 20 degrees a plane is outside even sbp-best's window.
  const Line sweeping{5.f, 0.0f, -12.f, 0.4f};
  const HandEvent wide({sweeping}, [](int, int p) { return p > 2; });
  EXPECT_TRUE(wide.tracks().empty());
}

TEST(SearchByPair, TwoTracksShareAHit) {
  // Two prompt lines crossing at plane 10: one hit there, on both tracks.
  const Line a{5.0f, 0.05f, 3.0f, 0.03f};
  const Line b{5.0f + 0.02f * 250.f, 0.05f - 0.02f, 3.0f - 0.01f * 250.f, 0.03f + 0.01f};
  const HandEvent ev({a, b}, [](int l, int p) { return l == 1 && p == 10; });  // b's hit there is a's
  const auto t = ev.tracks();
  ASSERT_EQ(t.size(), 2u);
  const std::int32_t shared = ev.hitsOfLine(0)[10];
  for (const auto& track : t) EXPECT_TRUE(std::binary_search(track.begin(), track.end(), shared));
  std::set<std::int32_t> all;
  for (const auto& track : t) all.insert(track.begin(), track.end());
  EXPECT_EQ(all.size(), ev.hits.size());
}

TEST(SearchByPair, BackwardTrack) {
  // From a vertex at z = 700 mm flying towards smaller z: found in the backward step.
  const Line backward{-0.05f * -700.f, -0.05f, 0.02f * -700.f, 0.02f};
  const HandEvent ev({backward});
  const auto t = ev.tracks();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0], ev.hitsOfLine(0));
}

TEST(SearchByPair, ThreeHitTracks) {
  // Three consecutive planes pointing at the beam: kept; with a plane gap: not.
  const HandEvent three({kPrompt}, [](int, int p) { return p < 20 || p > 22; });
  EXPECT_EQ(three.tracks().size(), 1u);
  const HandEvent gapped({kPrompt}, [](int, int p) { return !(p == 22 || p == 21 || p == 19); });
  EXPECT_TRUE(gapped.tracks().empty());
}

TEST(SearchByPair, Chi2OfAStraightLineIsZero) {
  const HandEvent ev({kPrompt});
  const auto h = ev.hitsOfLine(0);
  EXPECT_NEAR(straightLineChi2PerDof(ev.hits, h.data(), static_cast<int>(h.size())), 0.f, 1e-3f);
}
