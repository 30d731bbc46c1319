// Compress-store of a plane's hit columns (paper section 2.3, figure 9), in every form the
// backend's SIMD wrapper has (hasCompressMethod next to its compressStore). The tracking removes
// used hits with the Default form (reco/Tracking-inl.h, removeUsedHits); velobench-kernels
// measures every form through KernelSet::compressHits.
#include <cstdint>
#include <stdexcept>

#include "kernels/KernelSet.h"
#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_COMPRESS_STORE_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_COMPRESS_STORE_INL_H_
#undef VELOBENCH_COMPRESS_STORE_INL_H_
#else
#define VELOBENCH_COMPRESS_STORE_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

// Keeps the hits whose drop flag is 0; dst may be src (k never passes i).
template <CompressMethod M>
int compressHitsWith(ConstHitColumns src, const std::int32_t* drop, int n, HitColumns dst) {
  static_assert(s::hasCompressMethod(M));
  if constexpr (M == CompressMethod::Branchy) {
    int k = 0;
    for (int i = 0; i < n; ++i)
      if (!drop[i]) {
        dst.x[k] = src.x[i];
        dst.y[k] = src.y[i];
        dst.z[k] = src.z[i];
        dst.phi[k] = src.phi[i];
        dst.hit[k] = src.hit[i];
        dst.module[k] = src.module[i];
        ++k;
      }
    return k;
  } else if constexpr (M == CompressMethod::Branchless) {
    int k = 0;
    for (int i = 0; i < n; ++i) {
      dst.x[k] = src.x[i];
      dst.y[k] = src.y[i];
      dst.z[k] = src.z[i];
      dst.phi[k] = src.phi[i];
      dst.hit[k] = src.hit[i];
      dst.module[k] = src.module[i];
      k += drop[i] == 0;
    }
    return k;
  } else {
    int k = 0;
    for (int i = 0; i < n; i += s::kLanes) {
      const s::Mask tail = s::firstN(n - i);
      const s::Mask keep = tail & (s::loadI(drop + i, tail, s::setI(1)) == s::setI(0));
      s::compressStoreAs<M>(dst.x + k, keep, s::loadF(src.x + i, tail, s::setF(0.f)));
      s::compressStoreAs<M>(dst.y + k, keep, s::loadF(src.y + i, tail, s::setF(0.f)));
      s::compressStoreAs<M>(dst.z + k, keep, s::loadF(src.z + i, tail, s::setF(0.f)));
      s::compressStoreAs<M>(dst.phi + k, keep, s::loadF(src.phi + i, tail, s::setF(0.f)));
      s::compressStoreAs<M>(dst.module + k, keep, s::loadI(src.module + i, tail, s::setI(0)));
      k += s::compressStoreAs<M>(dst.hit + k, keep, s::loadI(src.hit + i, tail, s::setI(0)));
    }
    return k;
  }
}

inline bool hasCompressMethod(CompressMethod m) { return s::hasCompressMethod(m); }

inline int compressHits(CompressMethod method, ConstHitColumns src, const std::int32_t* drop, int n, HitColumns dst) {
  switch (method) {
#define VELOBENCH_CASE_(M)                                                      \
  case CompressMethod::M:                                                       \
    if constexpr (s::hasCompressMethod(CompressMethod::M))                      \
      return compressHitsWith<CompressMethod::M>(src, drop, n, dst);            \
    break;
    VELOBENCH_CASE_(Default)
    VELOBENCH_CASE_(Memory)
    VELOBENCH_CASE_(RegZeroed)
    VELOBENCH_CASE_(RegMerged)
    VELOBENCH_CASE_(RegMasked)
    VELOBENCH_CASE_(Table)
    VELOBENCH_CASE_(Branchy)
    VELOBENCH_CASE_(Branchless)
#undef VELOBENCH_CASE_
  }
  throw std::invalid_argument(std::string("compress method ") + compressMethodName(method) + " is not in backend " + s::kName);
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
