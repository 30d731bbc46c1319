#pragma once
// The tracking of one backend as one object per backend, like the kernels' KernelSet: each is
// compiled from reco/Tracking-inl.h in that backend's generated translation unit
// (reco/backends/, from kernels/backends/Backend.cpp.in).
#include "kernels/simd/Backend.h"
#include "reco/EventHits.h"
#include "reco/Fit.h"
#include "reco/Tracking.h"

namespace velobench {

struct TrackingBackend {
  Backend backend;
  const char* compiledFor;  // the SIMD wrapper's kName, as compiled
  // phi of every hit, by the fast atan2 (kernels/FastAtan2-inl.h).
  void (*computePhi)(EventHits& hits);
  // The tracking of one event (paper sections 2.4, 2.5) with N = candidates.
  void (*findTracks)(int candidates, const EventHits& hits, const TrackingParameters& params, TrackingWorkspace& ws,
                     TrackList& out);
  // Its two cores alone on prepared containers (benchmarks and tests): the seeding of one plane
  // triple (with params.search == Window, the planes of windowMinHits hits or more are searched by
  // windows and must be loaded sorted by phi, loadPlaneByPhi), and one extension step.
  void (*seedCore)(int candidates, PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, const TrackingParameters& params,
                   TrackingWorkspace& ws, Candidates& out);
  void (*extendCore)(Candidates& in, PlaneHits& plane, const TrackingParameters& params, TrackingWorkspace& ws,
                     Candidates& next);
  // The fit of every track (reco/Fit.h), kLanes tracks at a time (reco/Fit-inl.h).
  void (*fitTracks)(const EventHits& hits, const TrackList& tracks, FitWorkspace& ws, std::vector<FittedTrack>& out);
};

const TrackingBackend& trackingBackend(Backend b);

}  // namespace velobench
