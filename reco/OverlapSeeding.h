#pragma once
// Seeds from a module overlap, a step after the paper's tracking (on by default, off with
// --overlap-seeds false). Each plane is two modules, 12.5 mm apart in z, one each side of the
// beam; near the beam they overlap, and a particle crossing there leaves a hit in both. The
// paper's seeding needs hits in three planes, so a particle with three hits in two planes (two
// in the overlap of one, one in the next plane) is never seeded: most such particles leave the
// VELO acceptance or enter it there. This step pairs the free hits of the two modules of a plane
// that lie within `overlapSeedWindow` of each other in (x, y), extrapolates the pair's line into
// the adjacent plane on each side, and takes the closest free hit there (on the backend, with
// KernelSet::closestHit); a triplet is kept as a 3-hit track when the third hit's squared
// distance to that line is under maxScatterOverlapSeed. That cut is its own (0.03 mm^2 against
// 0.018 for the other 3-hit tracks) because the pair's lever arm is 12.5 mm against 25 mm or more
// for a seed in three planes, so the same hit resolution moves the extrapolation further; the
// value is tuned on the shared Bs->phi phi events (docs/tuning.md).
// Triplets are taken in increasing scatter while their hits are free. Returns the number of
// tracks added.
#include <array>
#include <cstdint>
#include <vector>

#include "kernels/KernelSet.h"
#include "reco/EventHits.h"
#include "reco/SelectedHits.h"
#include "reco/Tracking.h"

namespace velobench {

struct OverlapSeedWorkspace {
  std::vector<std::int32_t> inWindow;  // KernelSet::hitsInBox's output, with kSlack
  // A plane's hits parted by module where they are in x bins (SelectedHits::byX): the first
  // module's, and the other's positions, indices and bin starts (indices into the selection);
  // othersBefore: per hit of the plane, how many of the other module's come before it.
  std::vector<std::int32_t> firstModuleHits, otherHit, othersBefore;
  std::vector<float> otherX, otherY;
  std::array<std::int32_t, SelectedHits::kXBins + 1> otherStart{};
  std::vector<ScoredTriplet> triplets;
};

// A plane of a selection in x bins (f.byX) parted by module, as the pair search reads it: the
// first module's hits (indices into f, in f's order; their count is returned), the other's
// positions and indices in f's order, and otherStart[bin], the first of the other's in that bin or
// later.
int partPlaneByModule(const EventHits& hits, const SelectedHits& f, int plane, OverlapSeedWorkspace& ws);

// `free` holds the hits on no track (FreeHits::collect); the hits taken are cleared from it.
int seedOverlapPairs(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free,
                     OverlapSeedWorkspace& ws, TrackList& tracks);

}  // namespace velobench
