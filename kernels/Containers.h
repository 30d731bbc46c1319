#pragma once
// Everything that allocates is defined out of line (Containers.cpp), compiled once without
// backend flags: an inline std::vector member instantiated in an AVX-512 translation unit
// could otherwise be the copy the linker keeps for every caller.
//
// SoA containers of the tracking: the hits of one plane and the track candidates. Every array
// keeps kSlack elements past its capacity, so that a full-width vector store at the end (the
// compress-store of the emulated and merged forms) stays inside the allocation.
#include <cstdint>
#include <vector>

namespace velobench {

inline constexpr int kSlack = 16;           // widest backend's lane count
inline constexpr int kMaxTrackHits = 32;    // 26 planes, a few overlap hits; longer tracks stop growing

template <typename T>
struct PaddedArray {
  std::vector<T> data;
  T* get() { return data.data(); }
  const T* get() const { return data.data(); }
  void reserve(std::size_t n);  // Containers.cpp: kept out of the per-backend translation units
  T& operator[](std::size_t i) { return data[i]; }
  const T& operator[](std::size_t i) const { return data[i]; }
};

// The hits of one plane still free to use; used hits are compressed away, not flagged.
struct PlaneHits {
  PaddedArray<float> x, y, z, phi;
  PaddedArray<std::int32_t> hit;  // index into EventHits
  PaddedArray<std::int32_t> module;  // hits are ordered by module: the plane's first module, then its second
  PaddedArray<std::int32_t> used; // scratch flags of the step in progress, 0 outside it
  int n = 0;
  void reserve(std::size_t cap);
};

// Track candidates: the last two hits (prev, last) drive the straight-line extrapolation.
struct Candidates {
  PaddedArray<float> x0, y0, z0, x1, y1, z1, scatter;
  PaddedArray<std::int32_t> nHits, skipped, track;  // track: row in the TrackPool
  int n = 0;
  void reserve(std::size_t cap);
};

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
// are taken best first (acceptSeedsBestFirst).
inline constexpr float kNoSeedScatter = 1e30f;  // a P1 hit without a triplet under max_scatter_seeding

struct SeedChoices {
  PaddedArray<float> scatter;              // kNoSeedScatter where no triplet passes
  PaddedArray<std::int32_t> p0, p2, accepted;  // indices into P0 and P2; accepted: 0 or 1
  std::vector<std::int32_t> order;
  void reserve(std::size_t cap);
};

// Takes the seeds of a round in increasing scatter, each only while its three hits are free,
// and flags the hits used. Out of line and scalar: every backend takes the same seeds from the
// same choices.
void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& choices);

// Each candidate's choice in one plane of the extension, before the hits are shared out: the
// closest hit of the plane and the closest of the other module (the overlap hit).
inline constexpr float kNoHitScatter = 1e30f;  // no hit under the cut

struct ExtensionChoices {
  PaddedArray<float> best, other;            // squared distances; kNoHitScatter for none
  PaddedArray<std::int32_t> bestJ, otherJ;   // indices into the plane
  std::vector<std::int32_t> order;
  void reserve(std::size_t cap);
};

// Gives every hit of the plane to one candidate at most: a hit goes to the closest of the
// candidates whose closest hit it is; the others, closest first, take the closest hit still free
// under maxScatter instead (two particles close together would otherwise both take the nearer
// one's hit and leave the other's for a fake), or none. Overlap hits are given out after, only
// when still free. Marks the hits given in plane.used (non-zero); rewrites best, bestJ, other.
// Out of line and scalar, like acceptSeedsBestFirst: every backend shares out the same way.
void shareExtensionHits(const Candidates& in, PlaneHits& plane, float maxScatter, float maxScatterOverlap, ExtensionChoices& c);

// Finished tracks as rows of the pool.
struct FinishedTracks {
  PaddedArray<std::int32_t> track, nHits;
  PaddedArray<float> scatter;
  int n = 0;
  void reserve(std::size_t cap);
};

}  // namespace velobench
