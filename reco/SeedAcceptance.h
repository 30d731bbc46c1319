#pragma once
// Seeds taken best first (an addition to the paper's seeding, reco/Tracking.h): every P1 hit's
// best triplet of a round is known first (SeedChoices), then the seeds are taken in increasing
// scatter, each only while its three hits are free. The paper lets the lanes of one register race
// for hits; scalar and out of the backends, so every backend takes the same seeds from the same
// choices.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "reco/TrackingContainers.h"

namespace velobench {

// Sorts keys whose low 32 bits increase along the input (an index) into increasing order, by a
// stable radix sort on the high 32 bits, a byte a pass (a byte every key shares skipped): the
// seeds of a round grow with the hits of a plane, and std::sort's n log n compares cost more than
// the four linear passes (seeding at K = 8 overlays 456 against 481 us per event, avx512 on a
// Zen 5 VM; the same at K = 1). Below kRadixSortFrom keys, std::sort (the same order).
inline constexpr std::size_t kRadixSortFrom = 64;
void sortByHighHalf(std::span<std::uint64_t> keys, std::vector<std::uint64_t>& scratch);

// Takes the seeds of a round in increasing scatter, each only while its three hits are free, and
// flags the hits used (PlaneHits::used) and the choices accepted.
void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& choices);

}  // namespace velobench
