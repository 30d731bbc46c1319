#pragma once
// One implementation object per backend, each compiled in its own translation unit from the
// same sources (kernels/*-inl.h) with that backend's target flags; backendImpl() hands out the
// one for a backend (see simd/Backend.h for choosing it).
#include <cstdint>

#include "kernels/pipeline/EventHits.h"
#include "kernels/pipeline/Tracking.h"
#include "kernels/simd/Backend.h"

namespace velobench {

// Compress-store forms (kernels/CompressStore-inl.h); each backend has a subset.
enum class CompressMethod {
  Default,      // what the pipeline uses on this backend
  Memory,       // AVX-512 family: vcompressps straight to memory
  RegZeroed,    // AVX-512 family: zero-masked register compress + full store
  RegMerged,    // AVX-512 family: merge-masked register compress + full store
  RegMasked,    // AVX-512 family: merge-masked register compress + masked store
  Table,        // SSE / AVX2: lookup table + permute + full store
  Branchy,      // scalar: if (keep) out[n++] = v
  Branchless,   // scalar: out[n] = v; n += keep
};
const char* compressMethodName(CompressMethod m);

struct HitFieldsView {
  float *x, *y, *z, *phi;
  std::int32_t* id;
};
struct ConstHitFieldsView {
  const float *x, *y, *z, *phi;
  const std::int32_t* id;
};

struct BackendImpl {
  Backend backend;
  int lanes;
  bool (*hasCompressMethod)(CompressMethod);
  // Keeps the elements whose keep flag is non-zero; returns how many. dst needs kSlack slack.
  int (*compressSoA)(CompressMethod, ConstHitFieldsView src, const std::int32_t* keep, int n, HitFieldsView dst);
  // For each of n1 hits, the N nearest in phi of the n0 others: indices (-1 when fewer).
  void (*nearestPhi)(int N, const float* phi1, int n1, const float* phi0, int n0, std::int32_t* outIndex);
  void (*atan2)(const float* y, const float* x, float* out, int n);
  // The pipeline pieces.
  void (*computePhi)(EventHits& hits);
  void (*findTracks)(int candidates, const EventHits& hits, const TrackingParameters& params, TrackingWorkspace& ws,
                     TrackList& out);
  // Scattering cores alone, on prepared containers (benchmarks and tests).
  void (*seedCore)(int candidates, PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, const TrackingParameters& params,
                   TrackingWorkspace& ws, Candidates& out);
  void (*extendCore)(Candidates& in, PlaneHits& plane, const TrackingParameters& params, TrackingWorkspace& ws,
                     Candidates& next);
  // Index in [0, n) of the hit flagged available (1) closest to the straight line through `from`
  // with slopes (tx, ty), if its squared distance is under maxScatter; -1 otherwise. Ties go to
  // the lowest index on every backend. Used by the extension of track ends (TrackMerging.cpp) and
  // the overlap seeds (OverlapSeeding.cpp).
  int (*closestHit)(const float* x, const float* y, const float* z, const std::int32_t* available, int n, Point3 from, float tx,
                    float ty, float maxScatter);
};

const BackendImpl& backendImpl(Backend b);

}  // namespace velobench
