#pragma once
// Highway's CompressStore as a peer of the project's compress-store, with Highway's own dynamic
// dispatch (foreach_target: every target Highway compiles, the best the CPU has picked at run
// time), so that no translation unit is built with -m flags here either.
#include <cstdint>

namespace velobench::peers {
// Keeps src[i] where keep[i] != 0; returns how many.
int hwyCompressFloats(const float* src, const std::int32_t* keep, int n, float* dst);
// The Highway target that dispatch picks on this CPU ("AVX3", "AVX2", ...).
const char* hwyTargetName();
}  // namespace velobench::peers
