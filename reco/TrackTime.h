#pragma once
// 4D tracking: the hit times of a track compared along its line, as beam times
// (events/FlightTime.h). A hit joins a track when its beam time is within the time window of the
// track's (the mean of its hits'); without hit times, or with a window of 0, nothing is compared.
// The SIMD tracker does the same lane by lane (reco/Tracking-inl.h).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "events/FlightTime.h"
#include "reco/EventHits.h"
#include "reco/TrackingParameters.h"

namespace velobench {

inline bool usesTimes(const EventHits& hits, const TrackingParameters& params) { return hits.hasTimes() && params.timeWindow > 0; }

// The frame of the line through the hits a and b (distinct z): where it meets the beam and its
// flight per mm, flying away from the beam through a; its time is not set.
inline TrackTime lineFrameOf(const EventHits& e, std::int32_t a, std::int32_t b) {
  const float dz = e.z[b] - e.z[a];
  return lineFrame(e.x[a], e.y[a], e.z[a], (e.x[b] - e.x[a]) / dz, (e.y[b] - e.y[a]) / dz);
}

// The line through the hits a and b (distinct z), with the mean beam time of `hits`.
inline TrackTime trackTimeOf(const EventHits& e, std::int32_t a, std::int32_t b, const std::int32_t* hits, int n) {
  TrackTime tt = lineFrameOf(e, a, b);
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += tt.beamTime(e.z[hits[k]], e.t[hits[k]]);
  tt.t = static_cast<float>(sum / n);
  return tt;
}

// A track's time from its outermost hits' line (its hits in traversal order, of distinct z at the
// ends when it has more than one plane).
inline TrackTime trackTimeOf(const EventHits& e, const std::int32_t* hits, int n) {
  std::int32_t a = hits[0], b = hits[n - 1];
  if (std::abs(e.z[b] - e.z[a]) < 1.f) b = hits[n > 1 ? 1 : 0];
  if (std::abs(e.z[b] - e.z[a]) < 1.f) {  // one plane
    TrackTime tt = originFrame(e.z[a]);
    tt.t = e.t[a] - std::abs(e.z[a]) / kSpeedOfLight;
    return tt;
  }
  return trackTimeOf(e, a, b, hits, n);
}

// Whether the three hits of a proposed triplet (traversal order) agree in time as the SIMD
// seeding asks: the two of the pair (the first two) within the window, the third with their mean,
// on the line through the outer two.
inline bool timesAgree(const EventHits& e, const std::int32_t (&h)[3], float window) {
  const TrackTime tt = lineFrameOf(e, h[0], h[2]);
  const float b0 = tt.beamTime(e.z[h[0]], e.t[h[0]]), b1 = tt.beamTime(e.z[h[1]], e.t[h[1]]), b2 = tt.beamTime(e.z[h[2]], e.t[h[2]]);
  return std::abs(b0 - b1) < window && std::abs(b2 - 0.5f * (b0 + b1)) < window;
}

}  // namespace velobench
