#pragma once
// Seeds that share their first hit with a track, a step after the paper's tracking (on by
// default, off with --shared-hit-seeds false). The paper gives every hit to one track, which is
// right nearly everywhere but not at a vertex: particles that leave one point close together
// (the daughters of a decay, or of an interaction in a sensor) can share the first cluster they
// make, and once one track holds it, a partner that leaves only two more hits is never seeded.
// This step takes a pair of free hits a, b in two consecutive planes (|dx/dz| and |dy/dz| under
// sharedHitSeedMaxSlope) and the first (lowest z) hit c of a found track in the next plane down;
// the triplet is kept as a 3-hit track when c's squared distance to the line ab is under
// maxScatterSharedHitSeed. Only a track's first hit, and only forward (c below the pair in z):
// that is where two particles from one vertex part. The scatter cut is far under the other 3-hit
// tracks' (0.005 against 0.018 mm^2) because a free pair meets some track's first hit by chance
// more often than a seed's three free hits line up; the measurements behind each choice are in
// docs/tuning.md. The pair's slopes from c must also lie within sharedHitSeedMaxOpening (0.15) of
// those of the track's first segment (its first two hits in z): the partners this step finds open
// that little from the track (at 0.1 two From B particles of the 500 shared Bs->phi phi events are
// lost with --hits mc, at 0.15 none), while the cone of the slope cut alone holds ever more free
// hits as the occupancy grows (with the step off, the time per event at K = 8 fell by a tenth).
// Triplets are taken in increasing scatter while a and b are free; one first hit may be shared by
// several. Returns the number of tracks added.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/KernelSet.h"
#include "reco/EventHits.h"
#include "reco/SelectedHits.h"
#include "reco/Tracking.h"

namespace velobench {

// The slope window of the free pair (c, b), from the track's first hit c: within the cut's reach
// (under 0.1 mm over 25 mm) of the pair's own slope cut.
inline float sharedHitPairReach(const TrackingParameters& params) { return params.sharedHitSeedMaxSlope + 0.005f; }

struct SharedHitSeedWorkspace {
  std::vector<std::int32_t> firstHit;      // of each track: its lowest-z hit
  std::vector<float> firstTx, firstTy;     // of each track: the slopes from that hit to its next in z
  std::vector<std::int32_t> firstByPlane;  // the tracks, by the plane of their first hit
  std::array<std::int32_t, kNumPlanes + 1> firstStart{};
  // The searches' input and output (KernelSet::hitsInCone, linesPassingNearEach), the
  // output with kSlack: the hits b of one c and each one's range of hits a, the pairs kept.
  std::vector<std::int32_t> passingB, pairB, aBegin, aEnd;
  std::vector<std::int32_t> passingPairB, passingA;
  std::vector<float> passingScatter;
  std::vector<ScoredTriplet> triplets;  // the last hit is the shared one
};

// `free` holds the hits on no track (FreeHits::collect, then cleared of those other steps took);
// the hits taken are cleared from it. Where its hits are in x order (--search window), each
// search runs over the x range its cut allows: the same triplets (ties are broken by the hits,
// not their order), fewer hits tested.
int seedFromTrackFirstHits(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free,
                           SharedHitSeedWorkspace& ws, TrackList& tracks);

}  // namespace velobench
