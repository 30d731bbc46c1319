// The window searches' bounds (reco/PhiRanges.h, BlockedModuleBounds), per backend (see
// KernelSet::blockedBound): std::lower_bound or std::upper_bound over a sorted array from the
// last value of each of its full blocks of kSortedBlock (indexSortedBlocks, kernels/SortedBounds.h).
// The blocks below the value are counted with vectors over those last values, then the values
// below it in the one block where it falls: a few independent compares in place of the binary
// search's chain of log2(n) dependent loads, which bound the searches at K = 8 overlays.
#include <cstdint>

#include "kernels/KernelSet.h"
#include "kernels/SortedBounds.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_BLOCKED_BOUNDS_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_BLOCKED_BOUNDS_INL_H_
#undef VELOBENCH_BLOCKED_BOUNDS_INL_H_
#else
#define VELOBENCH_BLOCKED_BOUNDS_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

// How many of a[0, n) lie below v (Upper: at or below v). Whole vectors are read (the values past
// n are masked out after the load, which a masked load would make branch on some backends).
template <bool Upper>
[[gnu::always_inline]] inline int countBelow(const float* a, int n, s::Vf v) {
  int below = 0;
  for (int i = 0; i < n; i += s::kLanes) {
    const s::Mask in = s::firstN(n - i);
    const s::Vf x = s::loadF(a + i);
    below += __builtin_popcount(s::bits(in & (Upper ? x <= v : x < v)));
  }
  return below;
}

// firstNotBelow (Upper: firstAbove) of a[0, n), sorted, whose `blocks` full blocks end with
// blockLast[0, blocks) (indexSortedBlocks); both read up to kSlack past their ends.
template <bool Upper>
[[gnu::always_inline]] inline int blockedBound(const float* a, int n, const float* blockLast, int blocks, float value) {
  // One lane counts a value at a time, which costs more than the binary search's chain: the scalar
  // backend's extension took 3,179 against 2,848 us per event at K = 8 overlays with the count.
  if constexpr (s::kLanes == 1) return static_cast<int>(Upper ? firstAbove(a, n, value) : firstNotBelow(a, n, value));
  const s::Vf v = s::setF(value);
  const int begin = kSortedBlock * countBelow<Upper>(blockLast, blocks, v);
  return begin + countBelow<Upper>(a + begin, n - begin < kSortedBlock ? n - begin : kSortedBlock, v);
}

inline int blockedBoundOf(bool upper, const float* a, int n, const float* blockLast, int blocks, float value) {
  return upper ? blockedBound<true>(a, n, blockLast, blocks, value) : blockedBound<false>(a, n, blockLast, blocks, value);
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif
