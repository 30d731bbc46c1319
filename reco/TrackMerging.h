#pragma once
// Merging of split tracks, a step after the paper's tracking (on by default, off with
// --merge-segments false to run the paper's algorithm alone). A particle whose track bends
// more than max_scatter_extending allows between two planes (a hard scatter, or the long
// extrapolations of the downstream planes, 50 to 100 mm apart) loses its candidate there; the
// rest of its hits are seeded again a plane or two later, giving two tracks for one particle:
// a clone, and a lost last hit. This step joins a track that ends at plane k with one that
// starts at plane k-1 ... k-1-maxPlaneGap when their straight lines meet: at the middle z of
// the gap the two ends' positions differ by less than maxDistance and their slopes by less
// than maxSlopeDifference. Pairs are taken best first, each track joined at most once at each
// end; chains of three or more segments form as well. With hit times, two segments join only
// when their times agree within the time window.
#include <array>
#include <cstdint>
#include <vector>

#include "kernels/KernelSet.h"
#include "reco/EventHits.h"
#include "reco/SelectedHits.h"
#include "reco/Tracking.h"

namespace velobench {

struct MergeWorkspace {
  struct End {
    float x, y, z, tx, ty;  // a point on the track's straight line near this end, and its slopes
  };
  struct Pair {
    float distance;
    std::int32_t upstream, downstream;  // traversal order: `upstream` ends where `downstream` starts
  };
  std::vector<End> head, tail;  // head: the first hits in traversal order (largest z), tail: the last
  std::vector<std::int32_t> firstPlane, lastPlane, next, prev;
  // The joining's candidates: tracks by (first plane, slope bin of the head), a counting sort.
  static constexpr int kMaxSlopeBins = 64;
  std::vector<std::int32_t> bucket, byBucket, bucketStart;
  std::vector<Pair> pairs;
  TrackList merged;
  // End extension: the track of every hit (-1: free), tracks longest first, the added hits as
  // (track, hit) pairs, then grouped per track; per hit, whether it may be taken (free, or on a
  // 3-hit track).
  std::vector<std::int32_t> owner, order, length, addedHead, addedTail, headStart, tailStart, fill, headHits, tailHits;
  SelectedHits takeable;  // the hits an end may take: free, or on a 3-hit track
  std::vector<std::uint8_t> dropped;
  std::vector<std::int32_t> mayTake;  // per hit: 1 where it may be taken (SelectedHits::select's flags)
  // The test of which heads may grow (markTracksThatMayGrow): per track the first plane above its
  // head, the hit that gives its line and the flag; per line (a track's head), sorted by that
  // plane (probeStart: where each plane's lines begin; kNumPlanes holds the tracks that do not
  // grow), then, with the x bins, a plane's lines by the first bin each reaches.
  std::vector<std::int32_t> headPlane, headSecond, probeTrack, probeNear, probeBinLo, probeBinHi, sortedTrack, sortedBinLo, sortedBinHi;
  std::vector<std::uint8_t> mayGrow;
  std::vector<float> probeX, probeY, probeZ, probeTx, probeTy, sortedX, sortedY, sortedZ, sortedTx, sortedTy;
  std::array<std::int32_t, kNumPlanes + 2> probeStart{};
  std::array<std::int32_t, SelectedHits::kXBins + 1> probeBinStart{};
};

// Joins split tracks of `tracks` in place. Returns the number of joins made.
int mergeSplitTracks(const EventHits& hits, const TrackingParameters& params, MergeWorkspace& ws, TrackList& tracks);

// Extension of the tracks' ends, a step after the paper's tracking (on by default, off with
// --extend-ends false). The traversal meets a particle's hits from the largest z first, and
// seeding needs three consecutive planes with the right pair among the N nearest in phi: where
// that fails at the particle's first planes, its track is seeded a plane or two further on and
// those hits are left over: lost hits (the last hit of a forward particle), and 3-hit fakes made
// of them. The other end, where the extension gave up, the tracking searched already with the
// same cut: its search (--extend-low-z-ends) gave 12 hits to 7 of the 130,929 ends of the 500
// shared Bs->phi phi events, 8 of 70,525 on Upgrade 2, for 4% of the pipeline's time, so it is
// off by default. Longest tracks first,
// each end is extrapolated along its two outermost hits into the planes beyond it, allowing
// maxSkippedPlanes planes without a hit, and takes the closest hit under maxScatterExtending
// that is free or on a 3-hit track (which is then dissolved, its other hits freed); with hit
// times, one within the time window of the track's time. The 3-hit tracks grow too, after the
// longer ones: a fake made of leftover hits often holds the hit a real particle's 3-hit track
// lacks, and the track that takes it dissolves the fake (on the 500 shared Bs->phi phi events the
// fake rate 0.98 -> 0.85% at the same efficiencies; README). They grow in the order of their
// hits and only at their high-z ends, and take another 3-hit track's hit only where it fits
// their line better than that track's third hit fits its pair's. The heads that may grow are
// found first (markTracksThatMayGrow, the backend's hitsNearLines); the closest-hit search runs
// on the backend. Returns the number of hits added.
int extendTrackEnds(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, MergeWorkspace& ws, TrackList& tracks);

}  // namespace velobench
