#pragma once
// AVX256 backend: 8 lanes in ymm registers with AVX-512VL encodings and mask registers.
#define VB_NS avx256
#define VB_PREFIX _mm256
#define VB_LANES 8
#define VB_FLOAT __m256
#define VB_INT __m256i
#define VB_MASK __mmask8
#define VB_IOTA _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)
#define VB_GATHER(base, idx) _mm256_i32gather_ps(base, idx, 4)
#define VB_BITS_OF(a) _mm256_castps_si256(a)
#define VB_FLOAT_OF(a) _mm256_castsi256_ps(a)
#define VB_AND_BITS(a, b) _mm256_and_si256(a, b)
#define VB_OR_BITS(a, b) _mm256_or_si256(a, b)
#include "kernels/simd/AvxMasked-inl.h"
