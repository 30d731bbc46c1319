#pragma once
// Every backend's SIMD wrapper, each inside its own target region; the -inl.h kernels use the
// one their translation unit's VELOBENCH_TARGET names (simd/ForTarget.h).
#include "kernels/simd/Avx128.h"
#include "kernels/simd/Avx2.h"
#include "kernels/simd/Avx256.h"
#include "kernels/simd/Avx512.h"
#include "kernels/simd/Scalar.h"
#include "kernels/simd/Sse.h"
