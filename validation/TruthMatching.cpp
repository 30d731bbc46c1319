#include "validation/TruthMatching.h"

#include <algorithm>

namespace velobench {

ClusterToParticles::ClusterToParticles(const Truth& truth) {
  const std::size_t n = truth.clusters.size();
  begin.assign(n + 1, 0);
  for (const auto& p : truth.particles)
    for (auto c : p.clusters) ++begin[c + 1];
  for (std::size_t i = 0; i < n; ++i) begin[i + 1] += begin[i];
  particles.resize(begin[n]);
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for (std::uint32_t k = 0; k < truth.particles.size(); ++k)
    for (auto c : truth.particles[k].clusters) particles[fill[c]++] = k;
}

void matchTrack(std::span<const std::int32_t> hits, const ClusterToParticles& links, std::vector<std::uint32_t>& counts,
                std::vector<ParticleMatch>& out) {
  out.clear();
  counts.clear();  // particle indices, one per (hit, particle) link; counted by sorting
  for (auto h : hits)
    for (auto p : links.of(h)) counts.push_back(p);
  std::sort(counts.begin(), counts.end());
  const auto n = static_cast<std::uint32_t>(hits.size());
  for (std::size_t i = 0; i < counts.size();) {
    std::size_t j = i;
    while (j < counts.size() && counts[j] == counts[i]) ++j;
    const auto c = static_cast<std::uint32_t>(j - i);
    if (10u * c > 7u * n) out.push_back({counts[i], c});  // more than 70%, in integers
    i = j;
  }
}

}  // namespace velobench
