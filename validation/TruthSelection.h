#pragma once
// A sample's truth may list only some of its particles: the Upgrade 2 one lists those of at least
// 4 clusters on 4 modules, so a real 3-hit particle leaves clusters of no listed particle and its
// track counts as a fake. particlesOfAtLeast gives any truth that shape, so that on a sample whose
// truth lists every particle (the Upgrade 1 ones) the tracks the shorter list calls fakes can be
// matched against the whole list as well: real particles or random combinations.
#include "events/Event.h"

namespace velobench {

// The number of distinct modules the particle's clusters are on.
int moduleCount(const McParticle& p, const ClusterList& clusters);

// The truth with only the particles of at least `minHits` clusters on at least `minHits` modules;
// clusters and pixel links as they are. 0 keeps every particle.
Truth particlesOfAtLeast(const Truth& truth, int minHits);

}  // namespace velobench
