#include "reco/Pipeline.h"

#include <stdexcept>

#include "kernels/CandidateCounts.h"
#include <x86intrin.h>

#include "events/TruthLinks.h"

namespace velobench {

void hitsFromTruth(const Truth& truth, EventHits& hits) {
  hits.clear();
  const auto& c = truth.clusters;
  for (int m = 0; m < kNumModules; ++m) {
    if (m % 2 == 0) hits.planePrefix[planeOfModule(m)] = static_cast<std::uint32_t>(hits.size());
    for (auto i = c.modulePrefix[m]; i < c.modulePrefix[m + 1]; ++i) {
      hits.push(c.x[i], c.y[i], c.z[i], static_cast<std::int32_t>(i), m);
      if (!c.t.empty()) hits.t.push_back(c.t[i]);
    }
  }
  hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(hits.size());
}

Reconstruction::Reconstruction(const VeloGeometry& geometry, PipelineConfig config)
    : m_geometry(geometry), m_config(config), m_kernels(kernelSet(config.backend)), m_tracker(trackingBackend(config.backend)) {
  requireCompiledCandidateCount(config.candidates);
}

void Reconstruction::run(const Event& ev, StageTicks* ticks) {
  const std::uint64_t t0 = __rdtsc();
  if (m_config.hits == HitSource::Mc) {
    hitsFromTruth(ev.truth, m_hits);
  } else {
    m_errors += clusterEvent(m_kernels, ev.banks, m_geometry, m_clustering, m_hits).errors;
  }
  m_tracker.computePhi(m_hits);
  const std::uint64_t t1 = __rdtsc();
  if (m_config.tracker != Tracker::Simd) {
    // The baseline: its pair search and extension interleave, so its tracking time is all
    // counted as seeding; none of the SIMD tracker's additions run after it.
    searchByPair(m_hits, m_config.params, m_searchByPair, m_tracks);
    const std::uint64_t t2 = __rdtsc();
    if (m_config.fit) m_tracker.fitTracks(m_hits, m_tracks, m_fit, m_fitted);
    const std::uint64_t t3 = __rdtsc();
    if (ticks) {
      ticks->preparation += t1 - t0;
      ticks->seeding += t2 - t1;
      ticks->fit += t3 - t2;
    }
    return;
  }
  m_tracking.seedingTicks = 0;
  m_tracker.findTracks(m_config.candidates, m_hits, m_config.params, m_tracking, m_tracks);
  const std::uint64_t t2 = __rdtsc();
  mergeSplitTracks(m_hits, m_config.params, m_merging, m_tracks);
  extendTrackEnds(m_kernels, m_hits, m_config.params, m_merging, m_tracks);
  if (m_config.params.overlapSeeds || m_config.params.sharedHitSeeds)
    m_freeHits.collect(m_kernels, m_hits, m_tracks, m_config.params.search == Search::Window);
  seedOverlapPairs(m_kernels, m_hits, m_config.params, m_freeHits, m_overlapSeeds, m_tracks);
  seedFromTrackFirstHits(m_kernels, m_hits, m_config.params, m_freeHits, m_sharedHitSeeds, m_tracks);
  const std::uint64_t t2m = __rdtsc();
  if (m_config.fit) m_tracker.fitTracks(m_hits, m_tracks, m_fit, m_fitted);
  const std::uint64_t t3 = __rdtsc();
  if (ticks) {
    ticks->preparation += t1 - t0;
    ticks->seeding += m_tracking.seedingTicks;
    // Extending: its own ticks plus the bookkeeping of the traversal (plane loads, output).
    ticks->extending += (t2 - t1) - m_tracking.seedingTicks;
    ticks->merging += t2m - t2;
    ticks->fit += t3 - t2m;
  }
}

std::vector<std::vector<std::int32_t>> Reconstruction::trackMcClusters(const Truth& truth) const {
  std::vector<std::vector<std::int32_t>> out(m_tracks.size());
  for (std::size_t t = 0; t < m_tracks.size(); ++t) {
    for (auto k = m_tracks.offset[t]; k < m_tracks.offset[t + 1]; ++k) {
      const std::int32_t id = m_hits.id[m_tracks.hits[k]];
      out[t].push_back(m_config.hits == HitSource::Mc ? id : mcClusterOfChannel(truth, static_cast<std::uint32_t>(id)));
    }
  }
  return out;
}

}  // namespace velobench
