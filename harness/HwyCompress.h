#pragma once
// Highway's CompressStore as a peer of the project's compress-store, compiled in its own
// translation unit for AVX-512 (Highway's AVX3 target). Only call it where cpuSupports(avx512).
#include <cstdint>

namespace velobench::peers {
int hwyCompressFloats(const float* src, const std::int32_t* keep, int n, float* dst);
}
