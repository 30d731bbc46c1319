#pragma once
// Track fit (paper section 1.2): a simple Kalman filter per projection (x, tx) and (y, ty) with
// the pixel resolution as measurement error and a multiple-scattering term on the slopes; a track
// of fewer than 2 hits is left zeroed.
// Run towards the beam it gives the state closest to the beam line; run away from it, the state
// at the end of the VELO (z = 770 mm for forward tracks; z = -290 mm, the upstream end, for
// backward tracks). chi2 = sum over hits of (x0 + z tx - x)^2 + (y0 + z ty - y)^2, mm^2, with
// the beam state taken to z = 0.
#include <vector>

#include "reco/EventHits.h"
#include "reco/Tracking.h"

namespace velobench {

struct TrackState {
  float x, y, z;  // mm
  float tx, ty;   // slopes dx/dz, dy/dz
  float covX, covY, covTx, covTy;  // diagonal of the covariance
};

struct FittedTrack {
  TrackState beam;  // closest approach to the z axis
  TrackState end;   // end of the VELO
  float chi2;       // mm^2
  bool backward;
};

inline constexpr float kEndVeloZ = 770.f;
inline constexpr float kUpstreamEndVeloZ = -290.f;
inline constexpr float kFitMeasurementVariance = (0.055f * 0.055f) / 12.f;  // binary pixel resolution, mm^2
inline constexpr float kFitScatteringPerMm = 2.0e-8f;                        // slope variance added per mm travelled

// The fit runs on the tracking backend (TrackingBackend::fitTracks, reco/Fit-inl.h), kLanes
// tracks at a time; its buffers are reused from event to event.
struct FitWorkspace {
  static constexpr int kValuesPerState = 7;  // x, y, z, tx, ty, covX (= covY), covTx (= covTy)
  struct LaneBlock {
    std::vector<float> upX, upY, upZ, downX, downY, downZ;  // [hit][lane]
    std::vector<float> values;  // the two states of every lane, [state][value][lane]
    void ensure(int hits, int lanes) {
      const std::size_t n = std::size_t(hits) * std::size_t(lanes);
      if (upX.size() < n)
        for (auto* v : {&upX, &upY, &upZ, &downX, &downY, &downZ}) v->resize(n);
      values.resize(2 * std::size_t(kValuesPerState) * std::size_t(lanes));
    }
  };
  LaneBlock block;
  // The tracks by length, shortest first (a block's steps run to its longest track, so blocks of
  // mixed lengths would leave most lanes idle); lengths from kLengthBins - 1 share the last bin.
  static constexpr int kLengthBins = 32;
  std::vector<std::int32_t> byLength;
};

}  // namespace velobench
