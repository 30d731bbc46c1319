#pragma once
// Small hand-made inputs for the tracking tests: hits of one plane, straight lines through every
// plane, and the tracks and seeds they give, as sorted hit lists.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "reco/EventHits.h"
#include "reco/Tracking.h"
#include "reco/TrackingBackend.h"

namespace velobench::test {

struct Hit {
  float x, y, z;
  std::int32_t id;
};
inline void fillPlane(PlaneHits& p, const std::vector<Hit>& hits) {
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
inline std::vector<std::vector<std::int32_t>> seedsOf(TrackingWorkspace& ws, const Candidates& c) {
  std::vector<std::vector<std::int32_t>> out;
  for (int i = 0; i < c.n; ++i) {
    const std::int32_t* row = ws.pool.row(c.track[i]);
    out.push_back({row[0], row[1], row[2]});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Seeds of one plane triple on the backend under test, and the hits each plane has left.
struct SeedRun {
  std::vector<std::vector<std::int32_t>> seeds;
  int left0, left1, left2;
};
inline SeedRun seedTriple(const TrackingBackend& tracker, int candidates, int rounds, const std::vector<Hit>& p0, const std::vector<Hit>& p1,
                   const std::vector<Hit>& p2) {
  TrackingWorkspace ws;
  TrackingParameters params;
  params.seedingRounds = rounds;
  params.search = Search::All;  // the planes as filled, not sorted by phi
  PlaneHits a, b, c;
  fillPlane(a, p0);
  fillPlane(b, p1);
  fillPlane(c, p2);
  Candidates out;
  out.n = 0;
  tracker.seedCore(candidates, a, b, c, params, ws, out);
  return {seedsOf(ws, out), a.n, b.n, c.n};
}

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
inline void addTrack(TrackList& t, const std::vector<std::int32_t>& hits) {
  t.hits.insert(t.hits.end(), hits.begin(), hits.end());
  t.offset.push_back(static_cast<std::uint32_t>(t.hits.size()));
  t.scatter.push_back(0.f);
}
inline std::vector<std::vector<std::int32_t>> tracksOf(const TrackList& t) {
  std::vector<std::vector<std::int32_t>> out;
  for (std::size_t i = 0; i < t.size(); ++i) out.emplace_back(t.hits.begin() + t.offset[i], t.hits.begin() + t.offset[i + 1]);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace velobench::test
