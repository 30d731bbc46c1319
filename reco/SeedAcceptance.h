#pragma once
// Seeds taken best first (an addition to the paper's seeding, reco/Tracking.h): every P1 hit's
// best triplet of a round is known first (SeedChoices), then the seeds are taken in increasing
// scatter, each only while its three hits are free. The paper lets the lanes of one register race
// for hits; scalar and out of the backends, so every backend takes the same seeds from the same
// choices.
#include "reco/TrackingContainers.h"

namespace velobench {

// Takes the seeds of a round in increasing scatter, each only while its three hits are free, and
// flags the hits used (PlaneHits::used) and the choices accepted.
void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& choices);

}  // namespace velobench
