#pragma once
// The isolated hot kernels of one backend, as one object per backend (simdjson's
// implementation objects): each is compiled from the same sources (kernels/*-inl.h) in that
// backend's generated translation unit (kernels/backends/, from Backend.cpp.in). The pipeline
// calls these very functions, or the -inl.h templates they wrap; velobench-kernels measures
// them through this table (the README names the pipeline call of each benchmark).
#include <cstdint>

#include "kernels/CompressMethod.h"
#include "kernels/simd/Backend.h"

namespace velobench {

// The columns of a plane's hits (reco/TrackingContainers.h, PlaneHits) that travel together
// when hits are compacted.
struct HitColumns {
  float *x, *y, *z, *phi;
  std::int32_t *hit, *module;
};
struct ConstHitColumns {
  const float *x, *y, *z, *phi;
  const std::int32_t *hit, *module;
};

// A time requirement on the closest-hit search (4D tracking, reco/TrackTime.h): hit j qualifies
// only when |t[j] - (time + (z[j] - zBeam) * flightPerZ)| < window, its time against the one a
// particle of the line's beam time would have there (flightPerZ signed by the direction of
// flight, events/FlightTime.h).
struct TimeGate {
  const float* t;  // ns, one per hit
  float time, zBeam, flightPerZ, window;  // ns, mm, ns/mm, ns
};

struct KernelSet {
  Backend backend;
  int lanes;             // the SIMD wrapper's kLanes, as compiled
  const char* compiledFor;  // the wrapper's kName, as compiled: the dispatch test checks it
  bool (*hasCompressMethod)(CompressMethod);
  // Compress-store (paper section 2.3): keeps the hits whose drop flag is 0, in order, writing
  // `dst` (which may be `src`: the compaction runs forward); returns how many. dst needs kSlack
  // elements of slack. The tracking's removal of used hits is this call with the Default method.
  // A method the backend lacks is a std::invalid_argument.
  int (*compressHits)(CompressMethod, ConstHitColumns src, const std::int32_t* drop, int n, HitColumns dst);
  // For each of n1 hits, the N nearest in phi of the n0 others: indices (-1 when fewer), N per
  // hit. The seeding's nearestInPhi<N>, with its lanes written out.
  void (*nearestPhi)(int N, const float* phi1, int n1, const float* phi0, int n0, std::int32_t* outIndex);
  // std::lower_bound (upper: std::upper_bound) of `value` in a[0, n), sorted, whose `blocks` full
  // blocks of kSortedBlock end with blockLast[0, blocks) (indexSortedBlocks, kernels/SortedBounds.h):
  // the window searches' bounds over a plane sorted by phi (reco/PhiRanges.h, BlockedModuleBounds).
  // Both arrays are read in whole vectors: they need kSlack elements of slack.
  int (*blockedBound)(bool upper, const float* a, int n, const float* blockLast, int blocks, float value);
  // phi = fastAtan2(y, x) over n hits.
  void (*atan2)(const float* y, const float* x, float* out, int n);
  // Index in [0, n) of the hit flagged available (1) closest to the straight line through
  // (fromX, fromY, fromZ) with slopes (tx, ty), if its squared distance is under maxScatter; -1
  // otherwise. Ties go to the lowest index on every backend. The end extension of tracks
  // (reco/TrackMerging.cpp) and the overlap seeds (reco/OverlapSeeding.cpp) call it. With a
  // gate (nullptr for none) only the hits it lets through count.
  int (*closestHit)(const float* x, const float* y, const float* z, const std::int32_t* available, int n, float fromX,
                    float fromY, float fromZ, float tx, float ty, float maxScatter, const TimeGate* gate);
  // For each of nLines straight lines through (fromX, fromY, fromZ)[i] with slopes (tx, ty)[i]:
  // near[i] = 1 where one of the nHits hits lies under maxScatter of it (closestHit's squared
  // distance, every hit counted), 0 otherwise. The end extension's test of which tracks' heads may
  // grow (reco/TrackMerging.cpp); lanes are lines, kernels/HitsNearLines-inl.h.
  void (*hitsNearLines)(const float* x, const float* y, const float* z, int nHits, const float* fromX, const float* fromY,
                        const float* fromZ, const float* tx, const float* ty, int nLines, float maxScatter, std::int32_t* near);
  // The overlap seeds' pair search (reco/OverlapSeeding.cpp, kernels/HitsInBox-inl.h): the
  // indices j in [0, n), in order, of the hits with |x[j] - cx| and |y[j] - cy| at most half;
  // returns how many. out needs n + kSlack.
  int (*hitsInBox)(const float* x, const float* y, int n, float cx, float cy, float half, std::int32_t* out);
  // The shared-hit seeds' searches (reco/SharedHitSeeding.cpp, kernels/SharedHitPairs-inl.h).
  // hitsInCone: the indices j in [0, n), in order, of the hits whose slopes from
  // (fromX, fromY, fromZ), dx/dz and dy/dz, are within halfX of slopeX and halfY of slopeY:
  // |x[j] - fromX - slopeX dz| <= halfX |dz| and the same in y, dz = z[j] - fromZ (tested before
  // dividing); returns how many. out needs n + kSlack.
  int (*hitsInCone)(const float* x, const float* y, const float* z, int n, float fromX, float fromY, float fromZ, float slopeX, float slopeY,
                    float halfX, float halfY, std::int32_t* out);
  // linesPassingNearEach: for each of nb hits b (b[q] indexes x, y, z) and its range of hits a
  // [aBegin[q], aEnd[q]), the hits a whose straight line from b passes within sqrt(maxScatter)
  // of c = (cx, cy, cz) at c's z, with |dx| and |dy| from b at most maxSlope |dz|: b's and a's
  // indices and the squared distance of each such pair, by b in order, then by a; returns how
  // many. The outputs need the ranges' summed length + kSlack.
  int (*linesPassingNearEach)(const float* x, const float* y, const float* z, const std::int32_t* b, const std::int32_t* aBegin,
                              const std::int32_t* aEnd, int nb, float cx, float cy, float cz, float maxSlope, float maxScatter,
                              std::int32_t* outB, std::int32_t* outA, float* outScatter);
  // The indices i in [begin, end), in order, whose flags[i] is not 0; returns how many. The
  // selections of the hits the steps after the tracking may take (reco/SelectedHits.h,
  // kernels/FlaggedIndices-inl.h). out needs end - begin + kSlack.
  int (*flaggedIndices)(const std::int32_t* flags, int begin, int end, std::int32_t* out);
  // The SP words words[begin, end) (events/SuperPixel.h) parted by their isolated flag: the
  // indices of the flagged ones to isolatedAt, of the others to linkedAt, each in order; returns
  // how many are flagged. *increasing: whether the words' addresses strictly increase. The
  // clustering's first pass over a bank (reco/Clustering.cpp, kernels/IsolatedSpWords-inl.h).
  // Both outputs need end - begin + kSlack.
  int (*partIsolatedSpWords)(const std::uint32_t* words, int begin, int end, std::int32_t* isolatedAt, std::int32_t* linkedAt,
                             bool* increasing);
};

const KernelSet& kernelSet(Backend b);

}  // namespace velobench
