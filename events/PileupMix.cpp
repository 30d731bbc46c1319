#include "events/PileupMix.h"

#include <map>
#include <stdexcept>
#include <string>

#include "events/Error.h"
#include "events/SuperPixelMasks.h"

namespace velobench {

Event overlayEvents(const std::vector<const Event*>& parts) {
  if (parts.empty()) throw std::invalid_argument("overlayEvents: nothing to overlay");
  Event out;
  out.number = parts.front()->number;
  SuperPixelMasks sps;
  for (const Event* e : parts) sps.addBanks(e->banks);
  out.banks = sps.toBanks();

  out.hasTruth = true;
  bool times = true;
  for (const Event* e : parts) {
    out.hasTruth = out.hasTruth && e->hasTruth;
    times = times && !e->truth.clusters.t.empty();
  }
  if (!out.hasTruth) return out;

  auto& c = out.truth.clusters;
  // New index of cluster i of part p: module m's block in the mix, then the parts in order.
  std::vector<std::vector<std::uint32_t>> newIndex(parts.size());
  for (int m = 0; m < kNumModules; ++m) {
    c.modulePrefix[m] = static_cast<std::uint32_t>(c.x.size());
    for (std::size_t p = 0; p < parts.size(); ++p) {
      const auto& src = parts[p]->truth.clusters;
      newIndex[p].resize(src.size());
      for (std::uint32_t i = src.modulePrefix[m]; i < src.modulePrefix[m + 1]; ++i) {
        newIndex[p][i] = static_cast<std::uint32_t>(c.x.size());
        c.x.push_back(src.x[i]);
        c.y.push_back(src.y[i]);
        c.z.push_back(src.z[i]);
        if (times) c.t.push_back(src.t[i]);
      }
    }
  }
  c.modulePrefix[kNumModules] = static_cast<std::uint32_t>(c.x.size());

  std::map<std::uint32_t, std::uint32_t> links;  // channel -> MC cluster, the first event's on a collision
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (McParticle particle : parts[p]->truth.particles) {
      particle.key += static_cast<std::int64_t>(p) * kPileupKeyStride;
      for (auto& k : particle.clusters) k = newIndex[p][k];
      out.truth.particles.push_back(std::move(particle));
    }
    for (const auto& l : parts[p]->truth.pixelLinks) links.emplace(l.channel, newIndex[p][l.mcCluster]);
  }
  out.truth.pixelLinks.reserve(links.size());
  for (const auto& [channel, cluster] : links) out.truth.pixelLinks.push_back({channel, cluster});
  return out;
}

std::vector<Event> mixPileup(const std::vector<Event>& events, int k) {
  if (k < 1) throw std::invalid_argument("mixPileup: K = " + std::to_string(k) + " (at least 1)");
  if (k == 1) return events;
  std::vector<Event> out;
  out.reserve(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    std::vector<const Event*> parts;
    for (int j = 0; j < k; ++j) parts.push_back(&events[(i + static_cast<std::size_t>(j)) % events.size()]);
    out.push_back(overlayEvents(parts));
  }
  return out;
}

std::vector<Event> mixPileupChecked(std::vector<Event> events, int k, const std::string& input) {
  if (k < 1) throwInputError("--pileup-mix", std::to_string(k) + " is not a number of events to overlay (1 or more)");
  if (static_cast<std::size_t>(k) > events.size())
    throwInputError("--pileup-mix", std::to_string(k) + " needs at least " + std::to_string(k) + " events; " + input + " has " +
                                        std::to_string(events.size()));
  if (k == 1) return events;
  return mixPileup(events, k);
}

}  // namespace velobench
