#pragma once
// Why a tracker falls short of perfect: its clones, missed particles, lost last hits and fakes
// sorted into causes a person can act on. Counted for the Velo category with the paper's cuts
// (2 < eta < 5, non-electrons), using the same matching as the Validator.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "events/Event.h"
#include "validation/TruthMatching.h"

namespace velobench {

struct LossBreakdown {
  // Each extra track of a cloned particle, compared with its best track.
  std::uint64_t clonesSharingHits = 0;  // has clusters in common with the best track
  std::uint64_t clonesParallel = 0;     // no common cluster, but the two span common planes
  std::uint64_t clonesSplit = 0;        // the particle's hits cut in two along z (a gap)
  // Reconstructible particles without a track.
  std::uint64_t missed = 0;
  std::uint64_t missedNoSeed = 0;       // never three hits on three consecutive planes
  std::uint64_t missedHitsTaken = 0;    // more than a third of its clusters are on other tracks
  std::uint64_t missedImpure = 0;       // a track holds at least half of its clusters (but <= 70%)
  std::uint64_t missedOther = 0;
  // Reconstructed particles whose last cluster (in flight order) is not on the best track.
  std::uint64_t lastHitLost = 0;
  std::uint64_t lastHitTaken = 0;       // it is on another track
  std::uint64_t lastHitSamePlane = 0;   // it shares its plane with the particle's previous cluster
  std::uint64_t lastHitAfterGap = 0;    // at least one plane without a cluster before it
  std::uint64_t lastHitOther = 0;
  // Fake tracks by number of hits: 3, 4, 5, 6 or more.
  std::array<std::uint64_t, 4> fakesByHits{};
};

class LossAnalyser {
public:
  void addEvent(const Truth& truth, std::span<const std::vector<std::int32_t>> tracks);
  const LossBreakdown& result() const { return m_result; }

private:
  LossBreakdown m_result;
  std::vector<std::uint32_t> m_scratch;
  std::vector<ParticleMatch> m_matches;
};

nlohmann::json toJson(const LossBreakdown& b);
std::string toText(const LossBreakdown& b);

}  // namespace velobench
