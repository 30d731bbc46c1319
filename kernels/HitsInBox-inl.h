// The pair search of the overlap seeds (reco/OverlapSeeding.cpp), per backend (see
// KernelSet::hitsInBox): of a plane's hits in an x range, those within a square window of one hit.
// Lanes are hits; the few that pass are compress-stored (at K = 8 overlays, 0.4 pairs per first
// hit, from an x range of 29.5 hits of both modules).
#include <cstdint>

#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_HITS_IN_BOX_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_HITS_IN_BOX_INL_H_
#undef VELOBENCH_HITS_IN_BOX_INL_H_
#else
#define VELOBENCH_HITS_IN_BOX_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline int hitsInBox(const float* x, const float* y, int n, float cx, float cy, float half, std::int32_t* out) {
  const s::Vf vx = s::setF(cx), vy = s::setF(cy), h = s::setF(half);
  int k = 0;
  for (int j = 0; j < n; j += s::kLanes) {
    const s::Mask tail = s::firstN(n - j);
    const s::Vf dx = s::loadF(x + j, tail, s::setF(0.f)) - vx, dy = s::loadF(y + j, tail, s::setF(0.f)) - vy;
    const s::Mask pass = tail & (s::absF(dx) <= h) & (s::absF(dy) <= h);
    if (s::none(pass)) continue;
    k += s::compressStore(out + k, pass, s::iota() + s::setI(j));
  }
  return k;
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
