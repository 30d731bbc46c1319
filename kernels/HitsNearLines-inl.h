// Which lines have a hit within reach, per backend (see KernelSet::hitsNearLines): the end
// extension's test of which tracks' heads may grow (reco/TrackMerging.cpp). Lanes are lines and
// the hits are broadcast, the transpose of closestHit: a plane's lines are tested together, where
// a search per line paid for its branches and calls more than for its hits (most lines find
// none). Each lane computes closestHit's squared distance with the same operations.
#include <cstdint>

#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_HITS_NEAR_LINES_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_HITS_NEAR_LINES_INL_H_
#undef VELOBENCH_HITS_NEAR_LINES_INL_H_
#else
#define VELOBENCH_HITS_NEAR_LINES_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline void hitsNearLines(const float* x, const float* y, const float* z, int nHits, const float* fromX, const float* fromY, const float* fromZ,
                          const float* tx, const float* ty, int nLines, float maxScatter, std::int32_t* near) {
  const s::Vf cut = s::setF(maxScatter);
  for (int i = 0; i < nLines; i += s::kLanes) {
    const s::Mask tail = s::firstN(nLines - i);
    const s::Vf ax = s::loadF(fromX + i, tail, s::setF(0.f)), ay = s::loadF(fromY + i, tail, s::setF(0.f));
    const s::Vf az = s::loadF(fromZ + i, tail, s::setF(0.f));
    const s::Vf vtx = s::loadF(tx + i, tail, s::setF(0.f)), vty = s::loadF(ty + i, tail, s::setF(0.f));
    s::Mask found = s::firstN(0);
    for (int j = 0; j < nHits; ++j) {
      const s::Vf dz = s::setF(z[j]) - az;
      const s::Vf dx = s::fmadd(vtx, dz, ax - s::setF(x[j])), dy = s::fmadd(vty, dz, ay - s::setF(y[j]));
      found = found | (s::fmadd(dx, dx, dy * dy) < cut);
    }
    s::storeI(near + i, tail, s::select(found, s::setI(1), s::setI(0)));
  }
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
