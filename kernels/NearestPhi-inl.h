// Nearest-in-phi candidate search (paper section 2.4), per backend: for a vector of P1 hits,
// the N nearest P0 hits in phi, kept sorted in N registers of distances and indices (N is a
// compile-time constant, kernels/CandidateCounts.h, so the insertion network is unrolled into
// registers). Hits already used are not in the P0 container: they were compressed away. The
// seeding (reco/Tracking-inl.h, bestTriplets) calls nearestInPhi; KernelSet::nearestPhi writes
// its lanes out for the benchmarks and tests.
#include <cstddef>
#include <cstdint>

#include "kernels/CandidateCounts.h"
#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_NEAREST_PHI_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_NEAREST_PHI_INL_H_
#undef VELOBENCH_NEAREST_PHI_INL_H_
#else
#define VELOBENCH_NEAREST_PHI_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline s::Vf phiDistance(s::Vf a, s::Vf b) {
  const s::Vf d = s::absF(a - b);
  return s::minF(d, s::setF(6.28318531f) - d);
}

template <int N>
struct PhiCandidates {
  s::Vf distance[N];
  s::Vi index[N];
};

// Folds the P0 hits [begin, end) into the candidates (indices are positions in phi0).
template <int N>
inline void nearestInPhiOver(PhiCandidates<N>& c, s::Vf phi1, const float* phi0, int begin, int end) {
  for (int j = begin; j < end; ++j) {
    s::Vf d = phiDistance(phi1, s::setF(phi0[j]));
    s::Vi idx = s::setI(j);
    for (int k = 0; k < N; ++k) {
      const s::Mask closer = d < c.distance[k];
      const s::Vf dOut = s::select(closer, c.distance[k], d);
      const s::Vi iOut = s::select(closer, c.index[k], idx);
      c.distance[k] = s::select(closer, d, c.distance[k]);
      c.index[k] = s::select(closer, idx, c.index[k]);
      d = dOut;
      idx = iOut;
    }
  }
}

template <int N>
inline PhiCandidates<N> noPhiCandidates() {
  PhiCandidates<N> c;
  for (int k = 0; k < N; ++k) {
    c.distance[k] = s::setF(1e30f);
    c.index[k] = s::setI(-1);
  }
  return c;
}

template <int N>
inline PhiCandidates<N> nearestInPhi(s::Vf phi1, const float* phi0, int n0) {
  PhiCandidates<N> c = noPhiCandidates<N>();
  nearestInPhiOver(c, phi1, phi0, 0, n0);
  return c;
}

template <int N>
void nearestPhiArray(const float* phi1, int n1, const float* phi0, int n0, std::int32_t* out) {
  for (int i = 0; i < n1; i += s::kLanes) {
    const s::Mask tail = s::firstN(n1 - i);
    const auto c = nearestInPhi<N>(s::loadF(phi1 + i, tail, s::setF(0.f)), phi0, n0);
    const int lanes = n1 - i < s::kLanes ? n1 - i : s::kLanes;
    for (int k = 0; k < N; ++k)
      for (int l = 0; l < lanes; ++l) out[std::size_t(i + l) * N + k] = s::lane(c.index[k], l);
  }
}

inline void nearestPhi(int n, const float* phi1, int n1, const float* phi0, int n0, std::int32_t* out) {
  withCandidateCount(n, [&](auto N) { nearestPhiArray<decltype(N)::value>(phi1, n1, phi0, n0, out); });
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
