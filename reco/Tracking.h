#pragma once
// Tracking (paper sections 2.4 and 2.5): planes traversed from the last to the first with
// three plane containers recycled by pointer rotation; seeding with the N nearest-in-phi
// candidates and the best third hit over all hits of the next plane; extension of candidates
// plane by plane; used hits compressed away; candidates, next candidates and finished tracks
// partitioned with the compress-store. The per-backend code is Tracking-inl.h. Seeds and
// extension hits are given out best first (reco/SeedAcceptance.h, reco/ExtensionHitSharing.h),
// so that every backend takes the same and no two candidates share a hit.
#include <array>
#include <cstdint>
#include <vector>

#include "reco/TrackingContainers.h"

namespace velobench {

struct TrackingParameters {
  // Defaults of the paper's implementation in LHCb (VeloClusterTrackingSIMD): 0.1, 0.1 and 0.02
  // mm^2; these are tuned on the shared events with the additions below (README).
  float maxScatterSeeding = 0.08f;    // mm^2, squared distance of the third hit to the extrapolation
  float maxScatterExtending = 0.08f;  // mm^2
  float maxScatter3Hits = 0.018f;     // mm^2: three-hit tracks are kept only below this
  int maxSkippedPlanes = 1;          // planes without a hit a candidate survives
  int seedingRounds = 2;             // best-first seeding rounds per plane triple, while one takes seeds (1: no retry)
  bool overlapHits = true;           // also attach the hit of the other module of a plane (overlap)
  float maxScatterOverlap = 0.05f;   // mm^2, for that second hit
  // Joining of split tracks after the tracking (TrackMerging.h).
  bool mergeSegments = true;
  int mergeMaxPlaneGap = 0;               // planes without hits between the two segments
  float mergeMaxDistance = 1.0f;          // mm, between the two lines at the middle of the gap
  float mergeMaxSlopeDifference = 0.004f;  // between the two lines' slopes (dx/dz, dy/dz)
  bool extendEnds = true;                 // extension of both ends of the tracks (TrackMerging.h)
  bool overlapSeeds = true;               // 3-hit tracks from a module overlap (OverlapSeeding.h)
  float overlapSeedWindow = 5.0f;         // mm, |dx| and |dy| between the two hits of the pair
  float maxScatterOverlapSeed = 0.03f;    // mm^2, the third hit of an overlap seed (OverlapSeeding.h)
  bool sharedHitSeeds = true;             // 3-hit tracks sharing a track's first hit (SharedHitSeeding.h)
  float sharedHitSeedMaxSlope = 0.2f;     // |dx/dz| and |dy/dz| of the free pair
  float maxScatterSharedHitSeed = 0.005f;  // mm^2, the shared hit's distance to the pair's line
};

// Found tracks: hits are indices into EventHits, in traversal order (decreasing z).
struct TrackList {
  std::vector<std::uint32_t> offset{0};
  std::vector<std::int32_t> hits;
  std::vector<float> scatter;
  std::size_t size() const { return offset.size() - 1; }
  void clear() {
    offset.assign(1, 0);
    hits.clear();
    scatter.clear();
  }
};

struct TrackingWorkspace {
  std::array<PlaneHits, 3> planes;
  std::array<Candidates, 2> candidates;
  TrackPool pool;
  FinishedTracks finished;
  SeedChoices seeds;
  ExtensionChoices extension;
  // Time stamp counter ticks spent seeding, accumulated until reset by the caller (the rest of
  // the traversal is the extension's).
  std::uint64_t seedingTicks = 0;
};

}  // namespace velobench

namespace velobench {
struct EventHits;
// The traversal's bookkeeping (TrackingContainers.cpp).
void collectFinishedTracks(TrackingWorkspace& ws, TrackList& out);
void reservePhi(EventHits& hits);
void trimPhi(EventHits& hits);
// Fills the container with the hits of one plane (the tracking and the kernel benchmarks).
void loadPlane(const EventHits& hits, int plane, PlaneHits& p);
}  // namespace velobench
