#include "harness/benchmarks/HwyCompress.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "harness/benchmarks/HwyCompress.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace velobench::peers::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

int compressFloats(const float* src, const std::int32_t* keep, int n, float* dst) {
  const hn::ScalableTag<float> df;
  const hn::ScalableTag<std::int32_t> di;
  const int lanes = static_cast<int>(hn::Lanes(df));
  int k = 0, i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto m = hn::RebindMask(df, hn::Gt(hn::LoadU(di, keep + i), hn::Zero(di)));
    k += static_cast<int>(hn::CompressStore(hn::LoadU(df, src + i), m, df, dst + k));
  }
  for (; i < n; ++i)
    if (keep[i]) dst[k++] = src[i];
  return k;
}

}  // namespace velobench::peers::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace velobench::peers {
HWY_EXPORT(compressFloats);

int hwyCompressFloats(const float* src, const std::int32_t* keep, int n, float* dst) {
  return HWY_DYNAMIC_DISPATCH(compressFloats)(src, keep, n, dst);
}

const char* hwyTargetName() {
  const std::int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  return hwy::TargetName(targets & -targets);  // Highway's best target has the lowest bit
}
}  // namespace velobench::peers
#endif
