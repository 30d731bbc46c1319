#include "reco/Fit.h"

#include <cmath>
#include <utility>

namespace velobench {

namespace {
constexpr float kMeasurementVariance = (0.055f * 0.055f) / 12.f;  // binary pixel resolution, mm^2
constexpr float kScatteringPerMm = 2.0e-8f;                        // slope variance added per mm travelled

// Both projections at once: their covariances start equal and see the same steps, so they stay
// equal and are propagated once (the same operations as one filter per projection).
struct Filter2D {
  float x, y, tx, ty, pxx, pxt, ptt;
  void predict(float dz) {
    x += tx * dz;
    y += ty * dz;
    pxx += 2.f * dz * pxt + dz * dz * ptt;
    pxt += dz * ptt;
    ptt += kScatteringPerMm * std::abs(dz);
  }
  void update(float mx, float my) {
    const float s = pxx + kMeasurementVariance;
    const float kx = pxx / s, kt = pxt / s;
    const float rx = mx - x, ry = my - y;
    x += kx * rx;
    tx += kt * rx;
    y += kx * ry;
    ty += kt * ry;
    ptt -= kt * pxt;
    pxt -= kt * pxx;
    pxx -= kx * pxx;
  }
  TrackState state(float z) const { return {x, y, z, tx, ty, pxx, pxx, ptt, ptt}; }
};

Filter2D startAt(const EventHits& h, std::int32_t a, std::int32_t b) {
  const float dz = h.z[b] - h.z[a];
  return {h.x[a], h.y[a], (h.x[b] - h.x[a]) / dz, (h.y[b] - h.y[a]) / dz, kMeasurementVariance, 0.f, 1e-2f};
}

// The filter over the hits in order (indices into hits) and in reverse, in one loop: two
// independent chains of divisions, which the core overlaps. Returns the states at the last hit
// and at the first.
std::pair<TrackState, TrackState> filterBothWays(const EventHits& h, const std::int32_t* order, int n) {
  Filter2D up = startAt(h, order[0], order[1]), down = startAt(h, order[n - 1], order[n - 2]);
  float zUp = h.z[order[0]], zDown = h.z[order[n - 1]];
  for (int k = 1; k < n; ++k) {
    const auto i = order[k], j = order[n - 1 - k];
    up.predict(h.z[i] - zUp);
    down.predict(h.z[j] - zDown);
    up.update(h.x[i], h.y[i]);
    down.update(h.x[j], h.y[j]);
    zUp = h.z[i];
    zDown = h.z[j];
  }
  return {up.state(zUp), down.state(zDown)};
}

TrackState extrapolate(TrackState s, float z) {
  const float dz = z - s.z;
  s.x += s.tx * dz;
  s.y += s.ty * dz;
  s.z = z;
  return s;
}
}  // namespace

void fitTracks(const EventHits& h, const TrackList& tracks, std::vector<FittedTrack>& out) {
  out.resize(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const std::int32_t* hits = tracks.hits.data() + tracks.offset[t];
    const int n = static_cast<int>(tracks.offset[t + 1] - tracks.offset[t]);
    FittedTrack& f = out[t];
    if (n < 2) {
      f = {};
      continue;
    }
    // Hits are in traversal order (decreasing z). The end nearer the beam line is the origin.
    const auto hiZ = hits[0], loZ = hits[n - 1];
    const bool backward = std::hypot(h.x[hiZ], h.y[hiZ]) < std::hypot(h.x[loZ], h.y[loZ]);
    f.backward = backward;
    // Towards the beam: forward tracks in traversal order, backward ones in reverse.
    const auto [inOrder, reversed] = filterBothWays(h, hits, n);
    const TrackState& nearBeam = backward ? reversed : inOrder;
    const TrackState& farEnd = backward ? inOrder : reversed;
    const float t2 = nearBeam.tx * nearBeam.tx + nearBeam.ty * nearBeam.ty;
    const float zBeam = t2 > 0.f ? nearBeam.z - (nearBeam.x * nearBeam.tx + nearBeam.y * nearBeam.ty) / t2 : nearBeam.z;
    f.beam = extrapolate(nearBeam, zBeam);
    f.end = extrapolate(farEnd, backward ? kUpstreamEndVeloZ : kEndVeloZ);
    const TrackState atZero = extrapolate(nearBeam, 0.f);
    float chi2 = 0.f;
    for (int k = 0; k < n; ++k) {
      const auto i = hits[k];
      const float dx = atZero.x + h.z[i] * atZero.tx - h.x[i], dy = atZero.y + h.z[i] * atZero.ty - h.y[i];
      chi2 += dx * dx + dy * dy;
    }
    f.chi2 = chi2;
  }
}

}  // namespace velobench
