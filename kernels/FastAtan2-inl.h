// Fast atan2 for phi, per backend. Octant reduction to [0, 1], then the degree-11 odd
// polynomial of Abramowitz and Stegun 4.4.49 (error bound 1e-5 rad); the maximum error against
// std::atan2 over the full range is measured by tests/kernels/KernelsTest.cpp. The tracking's
// computePhi (reco/Tracking-inl.h) is atan2Array over the event's hits.
#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_FAST_ATAN2_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_FAST_ATAN2_INL_H_
#undef VELOBENCH_FAST_ATAN2_INL_H_
#else
#define VELOBENCH_FAST_ATAN2_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

// Always inlined: GCC 12 warns of _mm512_undefined_ps in an outlined copy (a false positive).
[[gnu::always_inline]] inline s::Vf fastAtan2(s::Vf y, s::Vf x) {
  const s::Vf ax = s::absF(x), ay = s::absF(y);
  const s::Vf mx = s::maxF(ax, ay), mn = s::minF(ax, ay);
  const s::Vf a = mn / s::maxF(mx, s::setF(1e-30f));
  const s::Vf a2 = a * a;
  s::Vf r = s::fmadd(s::setF(-0.0117212f), a2, s::setF(0.05265332f));
  r = s::fmadd(r, a2, s::setF(-0.11643287f));
  r = s::fmadd(r, a2, s::setF(0.19354346f));
  r = s::fmadd(r, a2, s::setF(-0.33262347f));
  r = s::fmadd(r, a2, s::setF(0.99997726f));
  r = r * a;
  r = s::select(ay > ax, s::setF(1.57079637f) - r, r);
  r = s::select(x < s::setF(0.f), s::setF(3.14159274f) - r, r);
  r = s::select(y < s::setF(0.f), s::setF(0.f) - r, r);
  return r;
}

inline void atan2Array(const float* y, const float* x, float* out, int n) {
  for (int i = 0; i < n; i += s::kLanes) {
    const s::Mask m = s::firstN(n - i);
    const s::Vf vy = s::loadF(y + i, m, s::setF(0.f)), vx = s::loadF(x + i, m, s::setF(1.f));
    s::storeF(out + i, m, fastAtan2(vy, vx));
  }
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
