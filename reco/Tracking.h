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
#include "reco/TrackingParameters.h"

namespace velobench {

// Found tracks: hits are indices into EventHits, in traversal order: decreasing z, plane by
// plane (a track's planes never increase along its hits; within a plane its hits, one or two
// modules', may come in either order of z).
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
  // Appends tracks [first, last) of `in` as they are, their hits in one copy: the steps that
  // rebuild a list change few tracks, and a copy per track cost more than the copying.
  void appendFrom(const TrackList& in, std::size_t first, std::size_t last) {
    if (first >= last) return;
    const std::uint32_t from = in.offset[first], base = static_cast<std::uint32_t>(hits.size());
    hits.insert(hits.end(), in.hits.begin() + from, in.hits.begin() + in.offset[last]);
    for (std::size_t t = first; t < last; ++t) offset.push_back(base + (in.offset[t + 1] - from));
    scatter.insert(scatter.end(), in.scatter.begin() + static_cast<std::ptrdiff_t>(first), in.scatter.begin() + static_cast<std::ptrdiff_t>(last));
  }
};

struct TrackingWorkspace {
  std::array<PlaneHits, 3> planes;
  std::array<Candidates, 2> candidates;
  TrackPool pool;
  FinishedTracks finished;
  SeedChoices seeds;
  ExtensionChoices extension;
  std::vector<PhiKey> planeOrder;        // scratch of loadPlaneByPhi
  PhiSortBuffers phiSort;                // scratch of loadPlaneByPhi
  std::vector<float> candidatePhi;       // scratch of sortCandidatesByPhi
  std::vector<std::int32_t> candidateBin, binStart;
  // Time stamp counter ticks spent seeding, accumulated until reset by the caller (the rest of
  // the traversal is the extension's).
  std::uint64_t seedingTicks = 0;
  int planesLoadedByPhi = 0;  // of the last event (the window search's choice, for the tests)
};

}  // namespace velobench

namespace velobench {
struct EventHits;
// The traversal's bookkeeping (TrackingContainers.cpp).
void collectFinishedTracks(TrackingWorkspace& ws, TrackList& out);
void reservePhi(EventHits& hits);
void trimPhi(EventHits& hits);
// Fills the container with the hits of one plane (the tracking and the kernel benchmarks), in
// hit order (by module), or sorted by phi for the window search (`order`: scratch).
void loadPlane(const EventHits& hits, int plane, PlaneHits& p);
void loadPlaneByPhi(const EventHits& hits, int plane, PlaneHits& p, std::vector<PhiKey>& order, PhiSortBuffers& sort);
void setZRange(PlaneHits& p);
}  // namespace velobench
