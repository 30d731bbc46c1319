#pragma once
// Extension hits given out one candidate each (an addition to the paper's extension, which lets
// candidates share a hit: two particles close together, the kaons of a phi, then both follow the
// nearer one's hits and leave the other's for a fake). Scalar and out of the backends, like the
// seed acceptance: every backend shares out the same way.
#include "reco/TrackingContainers.h"

namespace velobench {

// Gives every hit of the plane to one candidate at most: a hit goes to the closest of the
// candidates whose closest hit it is; the others, closest first, take the closest hit still free
// under maxScatter instead, or none. Overlap hits are given out after, only when still free. Marks
// the hits given in plane.used (non-zero); rewrites best, bestJ, other. With a time window (> 0;
// in.t, in.zBeam, in.flightPerZ and plane.t filled) the hit taken instead must be in time too.
void shareExtensionHits(const Candidates& in, PlaneHits& plane, float maxScatter, float maxScatterOverlap, ExtensionChoices& c,
                        float timeWindow = 0.f);

}  // namespace velobench
