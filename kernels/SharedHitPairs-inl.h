// The two searches of the shared-hit seeds (reco/SharedHitSeeding.cpp), per backend (see
// KernelSet::hitsInCone and KernelSet::linesPassingNearEach): a track's first hit c against
// the free hits b of the next plane, then the pairs (c, b) against the free hits a of the plane after.
// Lanes are hits; the few that pass are compress-stored. Where the backend has FMA the compiler
// fuses the products into the sums, so the scatters differ from the scalar and SSE backends' in
// the last bits, as in the other kernels: only a triplet at the cut can tell.
#include <cstdint>

#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_SHARED_HIT_PAIRS_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_SHARED_HIT_PAIRS_INL_H_
#undef VELOBENCH_SHARED_HIT_PAIRS_INL_H_
#else
#define VELOBENCH_SHARED_HIT_PAIRS_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline int hitsInCone(const float* x, const float* y, const float* z, int n, float fromX, float fromY, float fromZ, float slopeX, float slopeY,
                      float halfX, float halfY, std::int32_t* out) {
  const s::Vf fx = s::setF(fromX), fy = s::setF(fromY), fz = s::setF(fromZ), sx = s::setF(slopeX), sy = s::setF(slopeY);
  const s::Vf wx = s::setF(halfX), wy = s::setF(halfY);
  int k = 0;
  for (int j = 0; j < n; j += s::kLanes) {
    const s::Mask tail = s::firstN(n - j);
    const s::Vf dz = s::loadF(z + j, tail, s::setF(0.f)) - fz, adz = s::absF(dz);
    const s::Vf dx = s::loadF(x + j, tail, s::setF(0.f)) - fx, dy = s::loadF(y + j, tail, s::setF(0.f)) - fy;
    const s::Mask pass = tail & (s::absF(dx - sx * dz) <= wx * adz) & (s::absF(dy - sy * dz) <= wy * adz);
    k += s::compressStore(out + k, pass, s::iota() + s::setI(j));
  }
  return k;
}

// With u = a - b and v = c - b in (x, y), da and dc their z offsets: c's offset from the line ab
// at c's z is (v da - u dc) / da, tested before dividing. One call takes every b of one c: a
// call per pair cost more than its few hits' tests (about 6 per pair at K = 8 overlays).
inline int linesPassingNearEach(const float* x, const float* y, const float* z, const std::int32_t* b, const std::int32_t* aBegin,
                                const std::int32_t* aEnd, int nb, float cx, float cy, float cz, float maxSlope, float maxScatter,
                                std::int32_t* outB, std::int32_t* outA, float* outScatter) {
  const s::Vf slope = s::setF(maxSlope), cut = s::setF(maxScatter);
  int k = 0;
  for (int q = 0; q < nb; ++q) {
    const float bx = x[b[q]], by = y[b[q]], bz = z[b[q]];
    const s::Vf vbx = s::setF(bx), vby = s::setF(by), vbz = s::setF(bz);
    const s::Vf vx = s::setF(cx - bx), vy = s::setF(cy - by), dc = s::setF(cz - bz);
    for (int i = aBegin[q]; i < aEnd[q]; i += s::kLanes) {
      const s::Mask tail = s::firstN(aEnd[q] - i);
      const s::Vf da = s::loadF(z + i, tail, s::setF(0.f)) - vbz;
      const s::Vf ux = s::loadF(x + i, tail, s::setF(0.f)) - vbx, uy = s::loadF(y + i, tail, s::setF(0.f)) - vby;
      const s::Vf ex = vx * da - ux * dc, ey = vy * da - uy * dc;
      const s::Vf d2 = ex * ex + ey * ey, da2 = da * da, r = slope * s::absF(da);
      const s::Mask pass = tail & (d2 < cut * da * da) & (s::absF(ux) <= r) & (s::absF(uy) <= r);
      if (s::none(pass)) continue;  // nearly always
      s::compressStore(outScatter + k, pass, d2 / da2);
      s::compressStore(outB + k, pass, s::setI(b[q]));
      k += s::compressStore(outA + k, pass, s::iota() + s::setI(i));
    }
  }
  return k;
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
