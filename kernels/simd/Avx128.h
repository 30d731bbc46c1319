#pragma once
// AVX128 backend: 4 lanes in xmm registers with AVX-512VL encodings and mask registers.
#define VB_NS avx128
#define VB_PREFIX _mm
#define VB_LANES 4
#define VB_FLOAT __m128
#define VB_INT __m128i
#define VB_MASK __mmask8
#define VB_IOTA _mm_setr_epi32(0, 1, 2, 3)
#define VB_GATHER(base, idx) _mm_i32gather_ps(base, idx, 4)
#define VB_BITS_OF(a) _mm_castps_si128(a)
#define VB_FLOAT_OF(a) _mm_castsi128_ps(a)
#define VB_AND_BITS(a, b) _mm_and_si128(a, b)
#define VB_OR_BITS(a, b) _mm_or_si128(a, b)
#include "kernels/simd/AvxMasked-inl.h"
