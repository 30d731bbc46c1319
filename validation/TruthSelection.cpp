#include "validation/TruthSelection.h"

#include <bitset>

namespace velobench {

int moduleCount(const McParticle& p, const ClusterList& clusters) {
  std::bitset<kNumModules> modules;
  for (auto c : p.clusters) {
    const int m = clusters.moduleOf(c);
    if (m >= 0 && m < kNumModules) modules.set(std::size_t(m));
  }
  return int(modules.count());
}

Truth particlesOfAtLeast(const Truth& truth, int minHits) {
  Truth kept;
  kept.clusters = truth.clusters;
  kept.pixelLinks = truth.pixelLinks;
  for (const auto& p : truth.particles)
    if (int(p.clusters.size()) >= minHits && moduleCount(p, truth.clusters) >= minHits) kept.particles.push_back(p);
  return kept;
}

}  // namespace velobench
