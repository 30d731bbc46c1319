#pragma once
// The 2018 scalar Search by Pair (SbP) VELO tracking, the paper's baseline (section 1.3 and
// section 3), written from its description and the structure of LHCb's PatPixel/PrPixel family:
// hits ordered by phi in every plane; seeds from pairs of unused hits in neighbouring planes
// within a phi window whose slopes fit the acceptance; each seed extended plane by plane by
// linear extrapolation from its last two hits to the closest hit inside a search window (a
// tolerance plus a maximal scattering angle over the distance), abandoned after a number of
// consecutive planes without a hit; tracks of four or more hits kept under a chi2 per hit,
// three-hit tracks only when none of their hits is used and their chi2 is small; forward tracks
// (searched from the last plane towards the beam) and backward tracks (from the first plane
// downstream) in two steps, the second on the hits the first left; early cuts ("speed flags":
// the seed's distance to the beam axis). Same plain input and output as the SIMD tracker
// (EventHits in, TrackList out), as the paper did for fairness. Scalar code, one copy: the
// backend only changes the phi pass before it.
//
// Two configurations (reco/TrackingParameters.h, the sbp_* rows): sbp-best (phi window 20
// degrees, no beam cut: HLT2's) and sbp-fast (3 degrees and a 5 mm beam-distance cut on the seeds:
// HLT1's, for tracks from the collision and from b and c decays, not from strange ones).
#include <cstdint>
#include <vector>

#include "reco/EventHits.h"
#include "reco/Tracking.h"
#include "reco/TrackingParameters.h"

namespace velobench {

struct SearchByPairWorkspace {
  std::vector<std::int32_t> byPhi;  // hit indices, per plane ordered by phi (planes as in EventHits)
  std::vector<std::uint8_t> used;
  std::vector<std::int32_t> track, best;
};

void searchByPair(const EventHits& hits, const TrackingParameters& params, SearchByPairWorkspace& ws, TrackList& out);

// chi2 per degree of freedom of straight-line fits in x(z) and y(z) with the pixel resolution
// (55 um / sqrt(12)) as error; exposed for the tests.
float straightLineChi2PerDof(const EventHits& hits, const std::int32_t* track, int n);

}  // namespace velobench
