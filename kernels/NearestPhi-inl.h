// Nearest-in-phi candidate search (paper section 2.4), per backend: for a vector of P1 hits,
// the N nearest P0 hits in phi, kept sorted in N registers of keys that carry distance and index
// (N is a compile-time constant, kernels/CandidateCounts.h, so the insertion network is unrolled
// into registers). Hits already used are not in the P0 container: they were compressed away. The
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

// The N nearest so far, as sort keys: a key is the phi distance's float with its low bits replaced
// by the P0 index, so that one float min and max per place keep distances and indices together
// and ties go to the lower index, as the scan meets them (a compare and four blends per place
// made a chain of dependent blends per hit, the loop's bound). The low bits cleared are those
// the plane's indices need (10 for 1,024 hits): distances that agree to 2^-13 of themselves,
// under 1e-6 rad where neighbours lie 1e-3 apart, are told apart by index instead.
template <int N>
struct PhiCandidates {
  s::Vf key[N];
  s::Vi index[N];  // -1: none; set by every nearestInPhiOver
  std::int32_t indexMask = 0;
};

inline constexpr std::int32_t kNoPhiKeyBits = 0x7F7FFFFF;  // FLT_MAX: above any distance's key

template <int N>
inline PhiCandidates<N> noPhiCandidates(int n0) {
  PhiCandidates<N> c;
  int bits = 0;
  while (bits < 31 && (std::int32_t(1) << bits) < n0) ++bits;
  c.indexMask = std::int32_t((std::uint32_t(1) << bits) - 1u);
  for (int k = 0; k < N; ++k) {
    c.key[k] = s::floatOf(s::setI(kNoPhiKeyBits));
    c.index[k] = s::setI(-1);
  }
  return c;
}

// Folds the P0 hits [begin, end) into the candidates (indices are positions in phi0, below the
// n0 that made them).
template <int N>
inline void nearestInPhiOver(PhiCandidates<N>& c, s::Vf phi1, const float* phi0, int begin, int end) {
  const s::Vi distanceBits = s::setI(~c.indexMask);
  s::Vi jv = s::setI(begin);  // the index counted along: a broadcast from a register is two operations
  for (int j = begin; j < end; ++j, jv = jv + s::setI(1)) {
    const s::Vf d = phiDistance(phi1, s::setF(phi0[j]));
    s::Vf key = s::floatOf((s::bitsOf(d) & distanceBits) | jv);
    for (int k = 0; k < N; ++k) {
      const s::Vf kept = s::minF(key, c.key[k]);
      key = s::maxF(key, c.key[k]);
      c.key[k] = kept;
    }
  }
  const s::Vi none = s::setI(kNoPhiKeyBits), indexBits = s::setI(c.indexMask);
  for (int k = 0; k < N; ++k) {
    const s::Vi bits = s::bitsOf(c.key[k]);
    c.index[k] = s::select(bits == none, s::setI(-1), bits & indexBits);
  }
}

template <int N>
inline PhiCandidates<N> nearestInPhi(s::Vf phi1, const float* phi0, int n0) {
  PhiCandidates<N> c = noPhiCandidates<N>(n0);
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
