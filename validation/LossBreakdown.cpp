#include "validation/LossBreakdown.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "events/Geometry.h"
#include "validation/Validation.h"

namespace velobench {

namespace {
bool contains(const std::vector<std::int32_t>& track, std::uint32_t cluster) {
  return std::find(track.begin(), track.end(), std::int32_t(cluster)) != track.end();
}

// Whether three consecutive planes each hold a cluster of the particle (the seeding's need).
bool seedable(const std::vector<int>& planes) {
  std::array<bool, kNumPlanes> hit{};
  for (int p : planes) hit[p] = true;
  for (int p = 0; p + 2 < kNumPlanes; ++p)
    if (hit[p] && hit[p + 1] && hit[p + 2]) return true;
  return false;
}
}  // namespace

void LossAnalyser::addEvent(const Truth& truth, std::span<const std::vector<std::int32_t>> tracks) {
  const ClusterToParticles links(truth);
  const auto& c = truth.clusters;
  const std::size_t nParticles = truth.particles.size();
  std::vector<std::vector<std::uint32_t>> matched(nParticles);
  std::vector<std::int32_t> trackOfCluster(c.size(), -1);
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    for (auto h : tracks[t])
      if (h >= 0) trackOfCluster[h] = static_cast<std::int32_t>(t);
    matchTrack(tracks[t], links, m_scratch, m_matches);
    if (m_matches.empty()) ++m_result.fakesByHits[std::min<std::size_t>(std::max<std::size_t>(tracks[t].size(), 3) - 3, 3)];
    for (const auto& m : m_matches) matched[m.particle].push_back(static_cast<std::uint32_t>(t));
  }
  auto correctHits = [&](std::uint32_t t, const McParticle& p) {
    std::uint32_t n = 0;
    for (auto cl : p.clusters) n += contains(tracks[t], cl);
    return n;
  };
  for (std::size_t k = 0; k < nParticles; ++k) {
    const McParticle& p = truth.particles[k];
    if (!inCategory(p, Category::Velo, true)) continue;
    std::vector<std::uint32_t> ordered = p.clusters;
    const bool backward = p.eta < 0.f;
    std::sort(ordered.begin(), ordered.end(), [&](auto a, auto b) { return backward ? c.z[a] > c.z[b] : c.z[a] < c.z[b]; });
    std::vector<int> planes;
    for (auto cl : ordered) planes.push_back(planeOfModule(c.moduleOf(cl)));
    if (matched[k].empty()) {
      ++m_result.missed;
      std::uint32_t taken = 0, bestShare = 0;
      for (auto cl : ordered) {
        if (trackOfCluster[cl] >= 0) {
          ++taken;
          bestShare = std::max(bestShare, correctHits(std::uint32_t(trackOfCluster[cl]), p));
        }
      }
      if (!seedable(planes)) ++m_result.missedNoSeed;
      else if (2 * bestShare >= ordered.size()) ++m_result.missedImpure;
      else if (3 * taken > ordered.size()) ++m_result.missedHitsTaken;
      else ++m_result.missedOther;
      continue;
    }
    std::uint32_t best = matched[k][0], bestN = 0;
    for (auto t : matched[k])
      if (auto n = correctHits(t, p); n > bestN) bestN = n, best = t;
    auto planeSpan = [&](std::uint32_t t) {
      int lo = kNumPlanes, hi = -1;
      for (auto h : tracks[t])
        if (h >= 0) {
          const int pl = planeOfModule(c.moduleOf(std::size_t(h)));
          lo = std::min(lo, pl), hi = std::max(hi, pl);
        }
      return std::pair{lo, hi};
    };
    const auto [bLo, bHi] = planeSpan(best);
    for (auto t : matched[k]) {
      if (t == best) continue;
      bool shares = false;
      for (auto h : tracks[t]) shares |= h >= 0 && contains(tracks[best], std::uint32_t(h));
      const auto [lo, hi] = planeSpan(t);
      if (shares) ++m_result.clonesSharingHits;
      else if (lo <= bHi && bLo <= hi) ++m_result.clonesParallel;
      else ++m_result.clonesSplit;
    }
    const std::uint32_t last = ordered.back();
    if (!contains(tracks[best], last)) {
      ++m_result.lastHitLost;
      const std::size_t n = planes.size();
      if (trackOfCluster[last] >= 0) ++m_result.lastHitTaken;
      else if (planes[n - 1] == planes[n - 2]) ++m_result.lastHitSamePlane;
      else if (std::abs(planes[n - 1] - planes[n - 2]) > 1) ++m_result.lastHitAfterGap;
      else ++m_result.lastHitOther;
    }
  }
}

nlohmann::json toJson(const LossBreakdown& b) {
  return {{"clones", {{"sharing_hits", b.clonesSharingHits}, {"parallel", b.clonesParallel}, {"split", b.clonesSplit}}},
          {"missed",
           {{"total", b.missed},
            {"no_seed", b.missedNoSeed},
            {"impure", b.missedImpure},
            {"hits_taken", b.missedHitsTaken},
            {"other", b.missedOther}}},
          {"last_hit_lost",
           {{"total", b.lastHitLost},
            {"taken", b.lastHitTaken},
            {"same_plane", b.lastHitSamePlane},
            {"after_gap", b.lastHitAfterGap},
            {"other", b.lastHitOther}}},
          {"fakes_by_hits", {{"3", b.fakesByHits[0]}, {"4", b.fakesByHits[1]}, {"5", b.fakesByHits[2]}, {"6+", b.fakesByHits[3]}}}};
}

std::string toText(const LossBreakdown& b) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "losses, Velo 2 < eta < 5 non-electrons:\n"
                "  clones %llu: sharing hits with the best track %llu, parallel (no common hit) %llu, split along z %llu\n"
                "  missed %llu: no three consecutive planes %llu, impure (50-70%%) %llu, hits taken by other tracks %llu, other %llu\n"
                "  last hit lost %llu: on another track %llu, same plane as the previous hit %llu, after a plane gap %llu, other %llu\n"
                "  fakes by hits: 3: %llu, 4: %llu, 5: %llu, 6+: %llu\n",
                (unsigned long long)(b.clonesSharingHits + b.clonesParallel + b.clonesSplit), (unsigned long long)b.clonesSharingHits,
                (unsigned long long)b.clonesParallel, (unsigned long long)b.clonesSplit, (unsigned long long)b.missed,
                (unsigned long long)b.missedNoSeed, (unsigned long long)b.missedImpure, (unsigned long long)b.missedHitsTaken,
                (unsigned long long)b.missedOther, (unsigned long long)b.lastHitLost, (unsigned long long)b.lastHitTaken,
                (unsigned long long)b.lastHitSamePlane, (unsigned long long)b.lastHitAfterGap, (unsigned long long)b.lastHitOther,
                (unsigned long long)b.fakesByHits[0], (unsigned long long)b.fakesByHits[1], (unsigned long long)b.fakesByHits[2],
                (unsigned long long)b.fakesByHits[3]);
  return buf;
}

}  // namespace velobench
