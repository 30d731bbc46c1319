#include "harness/HwyCompress.h"

#include <hwy/highway.h>

namespace velobench::peers {

namespace hn = hwy::HWY_NAMESPACE;

int hwyCompressFloats(const float* src, const std::int32_t* keep, int n, float* dst) {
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

}  // namespace velobench::peers
