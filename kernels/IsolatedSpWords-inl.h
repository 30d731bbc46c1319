// The clustering's first look at a bank (reco/Clustering.cpp), per backend (see
// KernelSet::partIsolatedSpWords): the SP words parted by the front end's isolated flag, each
// part's bank indices in bank order, and whether the addresses strictly increase. The flag is
// random for about half the SPs of an event, so a branch on it mispredicts often; lanes are
// words, each part compress-stored whole vector by whole vector.
#include <cstdint>

#include "events/SuperPixel.h"
#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_ISOLATED_SP_WORDS_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_ISOLATED_SP_WORDS_INL_H_
#undef VELOBENCH_ISOLATED_SP_WORDS_INL_H_
#else
#define VELOBENCH_ISOLATED_SP_WORDS_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

// The addresses are under 2^31, so a signed compare orders them; the flag is the sign bit.
static_assert(kSpIsolatedBit == 0x80000000u && kSpAddressMask < kSpIsolatedBit, "the isolated flag is the sign bit, the address below it");

inline int partIsolatedSpWords(const std::uint32_t* words, int begin, int end, std::int32_t* isolatedAt, std::int32_t* linkedAt,
                               bool* increasing) {
  int nIsolated = 0;
  if constexpr (s::kLanes == 1) {
    // The plain loop: both indices stored, the count moved by the flag.
    bool ordered = true;
    std::uint32_t previousAddress = 0;  // the last word's address + 1: the first word's is above it
    for (int k = begin; k < end; ++k) {
      const std::uint32_t w = words[k];
      isolatedAt[nIsolated] = k;
      linkedAt[k - begin - nIsolated] = k;
      nIsolated += int(spIsolated(w));
      ordered &= spAddress(w) + 1 > previousAddress;
      previousAddress = spAddress(w) + 1;
    }
    *increasing = ordered;
    return nIsolated;
  }
  const auto* signedWords = reinterpret_cast<const std::int32_t*>(words);
  const s::Vi address = s::setI(std::int32_t(kSpAddressMask)), zero = s::setI(0);
  int nLinked = 0;
  std::uint32_t disordered = 0;
  for (int k = begin; k < end; k += s::kLanes) {
    const s::Mask tail = s::firstN(end - k);
    const s::Vi w = s::loadI(signedWords + k, tail, zero);
    // Each lane's previous word's address; the first word has none (-1: below every address).
    s::Vi previous = s::loadI(signedWords + k - 1, k == begin ? s::andNot(s::firstN(1), tail) : tail, zero) & address;
    if (k == begin) previous = s::select(s::firstN(1), s::setI(-1), previous);
    disordered |= s::bits(s::andNot((w & address) > previous, tail));
    const s::Vi index = s::iota() + s::setI(k);
    const s::Mask isolated = (zero > w) & tail;
    nIsolated += s::compressStore(isolatedAt + nIsolated, isolated, index);
    nLinked += s::compressStore(linkedAt + nLinked, s::andNot(isolated, tail), index);
  }
  *increasing = disordered == 0;
  return nIsolated;
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
