#pragma once
// SoA containers of the tracking: the hits of one plane, the track candidates, the hit lists of
// the tracks, and the choices of a seeding round and of an extension step before they are given
// out. Every array keeps kSlack elements past its capacity (kernels/PaddedArray.h).
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/KernelSet.h"
#include "kernels/PaddedArray.h"

namespace velobench {

inline constexpr int kMaxTrackHits = 32;    // 26 planes, a few overlap hits; longer tracks stop growing

// The hits of one plane still free to use; used hits are compressed away, not flagged. Ordered
// by module (the plane's first, then its second), within a module in hit order, or by phi for
// the window search.
struct PlaneHits {
  PaddedArray<float> x, y, z, phi;
  PaddedArray<float> t;           // ns (EventHits::t), loaded only when the tracking uses times
  PaddedArray<std::int32_t> hit;  // index into EventHits
  PaddedArray<std::int32_t> module;  // hits are ordered by module: the plane's first module, then its second
  PaddedArray<std::int32_t> used; // scratch flags of the step in progress, 0 outside it
  int n = 0;
  bool byPhi = false;  // each module's hits sorted by phi (loadPlaneByPhi), with the ranges below
  float zMin[2] = {0, 0}, zMax[2] = {0, 0};  // z range of each module's hits as loaded (the window search)
  float rMin[2] = {0, 0};  // mm, the least distance of each module's hits from the beam axis, as loaded (the window search)
  // Sorted planes: the last phi of every full block of kSortedBlock hits of each module
  // (indexSortedBlocks; made at the load and after each removal), from blockFrom[m] for module m,
  // for the window searches' bounds (BlockedModuleBounds). Made for blocksFor hits; -1: not made.
  PaddedArray<float> blockLastPhi;
  int blockFrom[3] = {0, 0, 0};
  int blocksFor = -1;
  void reserve(std::size_t cap);
  HitColumns columns() { return {x.get(), y.get(), z.get(), phi.get(), hit.get(), module.get()}; }
  ConstHitColumns columns() const { return {x.get(), y.get(), z.get(), phi.get(), hit.get(), module.get()}; }
};

// Track candidates: the last two hits (prev, last) drive the straight-line extrapolation.
// With times (reco/TrackTime.h): t is the mean beam time of tHits of its hits, zBeam and
// flightPerZ the seed's beam point and flight time per mm of z.
struct Candidates {
  PaddedArray<float> x0, y0, z0, x1, y1, z1, scatter, t, tHits, zBeam, flightPerZ;
  PaddedArray<std::int32_t> nHits, skipped, track;  // track: row in the TrackPool
  int n = 0;
  void reserve(std::size_t cap);
};

// Indexes the blocks of a plane loaded by phi (PlaneHits::blockLastPhi); none for the others.
void indexPhiBlocks(PlaneHits& p);

struct PhiKey {
  float phi;
  std::int32_t hit;
};
// Sorts the n phis phi[0, n) into out[0, n) as (phi, firstHit + index) keys, equal phis in index
// order (stable): a counting sort into four times as many buckets as keys over the keys' own
// range (a module sees half the circle), then an insertion sort that finishes each bucket, linear
// in the count where the keys spread (std::sort's n log n compares cost more than the windows save
// on planes of a few hundred hits; with a quarter as many buckets as keys over the whole circle,
// the insertion's moves and mispredicted exits cost as much as the rest). Four rather than two:
// fewer keys share a bucket, so fewer insertions move and mispredict (the extension, which loads
// the planes, took 343 against 353 us per event at K = 8 overlays, avx512 on a Zen 5 VM; with one
// bucket a key 378, eight 352, sixteen 384, where clearing and summing the counts cost more). A
// NaN (never a hit's) goes to the first bucket: the keys are then still each given once, in no
// defined order.
struct PhiSortBuffers {
  std::vector<std::int32_t> bucketStart, bucket;
};
void sortByPhi(const float* phi, std::int32_t firstHit, std::size_t n, PhiKey* out, PhiSortBuffers& b);

// Hit lists of every candidate ever made in the event, kMaxTrackHits per row.
struct TrackPool {
  std::vector<std::int32_t> hits;
  int rows = 0;
  int add() {
    if (hits.size() < std::size_t(rows + 1) * kMaxTrackHits) grow();
    return rows++;
  }
  void grow();
  std::int32_t* row(int r) { return hits.data() + std::size_t(r) * kMaxTrackHits; }
};

// The best triplet of each hit of the middle plane P1 in one seeding round, before the seeds
// are taken best first (acceptSeedsBestFirst, reco/SeedAcceptance.h).
inline constexpr float kNoSeedScatter = 1e30f;  // a P1 hit without a triplet under max_scatter_seeding

// The window search's pair candidates of one seeding round (bestTriplets, where P2 is searched by
// windows): each valid (P1 hit, k-th nearest P0 hit) with its line and the phi window of the P2
// hits it can take in each module, then ordered by where the window lies, so that a vector of
// pairs searches the union of close windows. Per slot k * P1 hits + P1 index: the pair's P0 hit
// and the best third hit found.
struct SeedPairs {
  PaddedArray<float> x1, y1, z1, tx, ty, zBeam, flightPerZ, tPair, centre0, half0, centre1, half1;
  PaddedArray<std::int32_t> slot, order;
  PaddedArray<float> bestScatter;
  PaddedArray<std::int32_t> bestJ, p0;
  std::vector<std::int32_t> key, bucketStart;
  int n = 0;
  void reserve(std::size_t pairs);
};

struct SeedChoices {
  PaddedArray<float> scatter;              // kNoSeedScatter where no triplet passes
  PaddedArray<std::int32_t> p0, p2, accepted;  // indices into P0 and P2; accepted: 0 or 1
  std::vector<std::uint64_t> order;  // (scatter's bits, P1 index) as one sort key
  std::vector<std::uint64_t> orderScratch;  // sortByHighHalf's
  SeedPairs pairs;
  void reserve(std::size_t cap);
};

// Each candidate's choice in one plane of the extension, before the hits are shared out: the
// closest hit of the plane and the closest of the other module (the overlap hit).
inline constexpr float kNoHitScatter = 1e30f;  // no hit under the cut

struct ExtensionChoices {
  PaddedArray<float> best, other;            // squared distances; kNoHitScatter for none
  PaddedArray<std::int32_t> bestJ, otherJ;   // indices into the plane
  std::vector<std::int32_t> order;
  // Sized by reserve, by index: the candidates with a hit, and those with an overlap hit too.
  std::vector<std::int32_t> withHit, withOverlap;
  void reserve(std::size_t cap);
};

// Finished tracks as rows of the pool.
struct FinishedTracks {
  PaddedArray<std::int32_t> track, nHits;
  PaddedArray<float> scatter;
  int n = 0;
  void reserve(std::size_t cap);
};

}  // namespace velobench
