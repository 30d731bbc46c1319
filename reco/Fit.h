#pragma once
// Track fit (paper section 1.2): a simple Kalman filter per projection (x, tx) and (y, ty) with
// the pixel resolution as measurement error and a multiple-scattering term on the slopes.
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

void fitTracks(const EventHits& hits, const TrackList& tracks, std::vector<FittedTrack>& out);

}  // namespace velobench
