#include "reco/Fit.h"

#include <cmath>

namespace velobench {

namespace {
constexpr float kMeasurementVariance = (0.055f * 0.055f) / 12.f;  // binary pixel resolution, mm^2
constexpr float kScatteringPerMm = 2.0e-8f;                        // slope variance added per mm travelled

struct Filter1D {
  float x, t, pxx, pxt, ptt;
  void predict(float dz) {
    x += t * dz;
    pxx += 2.f * dz * pxt + dz * dz * ptt;
    pxt += dz * ptt;
    ptt += kScatteringPerMm * std::abs(dz);
  }
  void update(float m) {
    const float s = pxx + kMeasurementVariance;
    const float kx = pxx / s, kt = pxt / s;
    const float r = m - x;
    x += kx * r;
    t += kt * r;
    ptt -= kt * pxt;
    pxt -= kt * pxx;
    pxx -= kx * pxx;
  }
};

// Filters hits in the given order (indices into hits); returns the state at the last one.
TrackState filter(const EventHits& h, const std::int32_t* order, int n, int step) {
  const int first = step > 0 ? 0 : n - 1;
  const int second = first + step;
  const auto a = order[first], b = order[second];
  const float dz = h.z[b] - h.z[a];
  const float tx = (h.x[b] - h.x[a]) / dz, ty = (h.y[b] - h.y[a]) / dz;
  Filter1D fx{h.x[a], tx, kMeasurementVariance, 0.f, 1e-2f}, fy{h.y[a], ty, kMeasurementVariance, 0.f, 1e-2f};
  float z = h.z[a];
  for (int k = second; k >= 0 && k < n; k += step) {
    const auto i = order[k];
    const float d = h.z[i] - z;
    fx.predict(d);
    fy.predict(d);
    fx.update(h.x[i]);
    fy.update(h.y[i]);
    z = h.z[i];
  }
  return {fx.x, fy.x, z, fx.t, fy.t, fx.pxx, fy.pxx, fx.ptt, fy.ptt};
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
    const TrackState nearBeam = filter(h, hits, n, backward ? -1 : 1);
    const TrackState farEnd = filter(h, hits, n, backward ? 1 : -1);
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
