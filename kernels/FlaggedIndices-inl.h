// The selections of the steps after the tracking (reco/SelectedHits.h), per backend (see
// KernelSet::flaggedIndices): the indices of the hits whose flag is set, in order. Lanes are hits;
// the set lanes' indices are compress-stored whole vector by whole vector, with no branch on a
// flag (on the MDF events a tenth of the hits are free, and the scalar loop of a store and a count
// per hit was a sixth of the end extension, a fifth of collecting the free hits).
#include <cstdint>

#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_FLAGGED_INDICES_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_FLAGGED_INDICES_INL_H_
#undef VELOBENCH_FLAGGED_INDICES_INL_H_
#else
#define VELOBENCH_FLAGGED_INDICES_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline int flaggedIndices(const std::int32_t* flags, int begin, int end, std::int32_t* out) {
  int k = 0;
  if constexpr (s::kLanes == 1) {
    // The plain loop: every index stored, the count moved by the flag. Through the one-lane
    // wrapper's masked load and tail mask it took twice as long (flagged_indices/scalar).
    for (int i = begin; i < end; ++i) {
      out[k] = i;
      k += flags[i] != 0;
    }
    return k;
  }
  for (int i = begin; i < end; i += s::kLanes) {
    const s::Mask tail = s::firstN(end - i);
    const s::Mask set = s::andNot(s::loadI(flags + i, tail, s::setI(0)) == s::setI(0), tail);
    k += s::compressStore(out + k, set, s::iota() + s::setI(i));
  }
  return k;
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
