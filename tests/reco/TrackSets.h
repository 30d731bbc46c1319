#pragma once
// The tracks of a reconstruction as a set of hit-id lists (each sorted), for comparing two runs
// track for track whatever their order.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <set>
#include <vector>

#include "reco/Pipeline.h"
#include "validation/Validation.h"

namespace velobench::test {

using TrackSet = std::set<std::vector<std::int32_t>>;

inline TrackSet trackSetOf(const Reconstruction& reco) {
  TrackSet set;
  const auto& t = reco.tracks();
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::vector<std::int32_t> ids;
    for (auto h = t.offset[k]; h < t.offset[k + 1]; ++h) ids.push_back(reco.hits().id[t.hits[h]]);
    std::sort(ids.begin(), ids.end());
    set.insert(std::move(ids));
  }
  return set;
}

// Tracks in one list and not the other, over every event.
inline std::size_t differingTracks(const std::vector<TrackSet>& a, const std::vector<TrackSet>& b) {
  std::size_t n = 0;
  for (std::size_t e = 0; e < a.size() && e < b.size(); ++e) {
    std::vector<std::vector<std::int32_t>> diff;
    std::set_symmetric_difference(a[e].begin(), a[e].end(), b[e].begin(), b[e].end(), std::back_inserter(diff));
    n += diff.size();
  }
  return n;
}

// One reconstruction's physics over the events and its tracks per event.
struct ReconstructionOutcome {
  ValidationResult physics;
  std::vector<TrackSet> tracks;  // per event
};

inline ReconstructionOutcome reconstructAll(const VeloGeometry& geometry, const PipelineConfig& config, const std::vector<Event>& events) {
  Reconstruction reco(geometry, config);
  Validator v;
  ReconstructionOutcome out;
  for (const auto& ev : events) {
    reco.run(ev);
    v.addEvent(ev.truth, reco.trackMcClusters(ev.truth));
    out.tracks.push_back(trackSetOf(reco));
  }
  out.physics = v.result();
  return out;
}

}  // namespace velobench::test
