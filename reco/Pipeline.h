#pragma once
// The full reconstruction of one event on one backend: data preparation (clustering of the
// raw banks, or the MC clusters of a JSON event taken as they are), phi, tracking, fit.
// One Reconstruction per thread: it owns every buffer, so nothing is allocated per event
// once they have grown.
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"
#include "kernels/KernelSet.h"
#include "reco/Clustering.h"
#include "reco/EventHits.h"
#include "reco/Fit.h"
#include "reco/OverlapSeeding.h"
#include "reco/SearchByPair.h"
#include "reco/SharedHitSeeding.h"
#include "reco/TrackMerging.h"
#include "reco/Tracking.h"
#include "reco/TrackingBackend.h"

namespace velobench {

enum class HitSource { Raw, Mc };

struct PipelineConfig {
  Tracker tracker = Tracker::Simd;
  Backend backend = Backend::Scalar;  // already resolved (see resolveBackend)
  int candidates = 3;
  TrackingParameters params;
  HitSource hits = HitSource::Raw;
  bool fit = true;
};

struct StageTicks {
  std::uint64_t preparation = 0, seeding = 0, extending = 0, merging = 0, fit = 0;
  StageTicks& operator+=(const StageTicks& o) {
    preparation += o.preparation;
    seeding += o.seeding;
    extending += o.extending;
    merging += o.merging;
    fit += o.fit;
    return *this;
  }
};

// Fills EventHits from the MC clusters of an imported event (id = MC cluster index).
void hitsFromTruth(const Truth& truth, EventHits& hits);

class Reconstruction {
public:
  Reconstruction(const VeloGeometry& geometry, PipelineConfig config);

  // Reconstructs one event; the results stay valid until the next call.
  void run(const Event& ev, StageTicks* ticks = nullptr);

  const EventHits& hits() const { return m_hits; }
  const TrackList& tracks() const { return m_tracks; }
  const std::vector<FittedTrack>& fitted() const { return m_fitted; }
  const BankErrors& bankErrors() const { return m_errors; }
  const PipelineConfig& config() const { return m_config; }
  // The backend whose code runs: what the dispatch tables handed out for config().backend.
  Backend backendRun() const { return m_tracker.backend; }

  // MC cluster of every hit of every track (kNoMcCluster for none), for validation.
  std::vector<std::vector<std::int32_t>> trackMcClusters(const Truth& truth) const;

private:
  const VeloGeometry& m_geometry;
  PipelineConfig m_config;
  const KernelSet& m_kernels;
  const TrackingBackend& m_tracker;
  ClusteringWorkspace m_clustering;
  TrackingWorkspace m_tracking;
  MergeWorkspace m_merging;
  FreeHits m_freeHits;  // for the overlap and shared-hit seeds
  OverlapSeedWorkspace m_overlapSeeds;
  SharedHitSeedWorkspace m_sharedHitSeeds;
  SearchByPairWorkspace m_searchByPair;
  EventHits m_hits;
  TrackList m_tracks;
  FitWorkspace m_fit;
  std::vector<FittedTrack> m_fitted;
  BankErrors m_errors;
};

}  // namespace velobench
