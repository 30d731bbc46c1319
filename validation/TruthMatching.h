#pragma once
// Links reconstructed hits to Monte-Carlo truth: hits are MC cluster indices (tracking on the
// clusters of the JSON events) or LHCb channel ids (tracking on clusters made from raw banks,
// linked through the digitiser's pixel links).
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/TruthLinks.h"

namespace velobench {

// For each MC cluster, the particles that made it (compressed rows).
struct ClusterToParticles {
  std::vector<std::uint32_t> begin;  // size clusters + 1
  std::vector<std::uint32_t> particles;
  explicit ClusterToParticles(const Truth& truth);
  std::span<const std::uint32_t> of(std::int32_t cluster) const {
    if (cluster < 0 || std::size_t(cluster) + 1 >= begin.size()) return {};
    return {particles.data() + begin[cluster], particles.data() + begin[cluster + 1]};
  }
};

struct ParticleMatch {
  std::uint32_t particle;
  std::uint32_t correctHits;
};

// Paper section 1.2: a track matches a particle when more than 70% of its hits belong to it.
// As in LHCb's track checker, a track is linked to every particle that passes (several only
// when particles share clusters); a track linked to none is a fake. Returns the matches in
// `out` (cleared first).
void matchTrack(std::span<const std::int32_t> trackMcClusters, const ClusterToParticles& links,
                std::vector<std::uint32_t>& scratch, std::vector<ParticleMatch>& out);

}  // namespace velobench
