#pragma once
// AVX-512 backend (F/VL/BW/DQ): 16 lanes in zmm registers.
#define VB_NS avx512
#define VB_PREFIX _mm512
#define VB_LANES 16
#define VB_FLOAT __m512
#define VB_INT __m512i
#define VB_MASK __mmask16
#define VB_IOTA _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)
#define VB_GATHER(base, idx) _mm512_i32gather_ps(idx, base, 4)
#define VB_BITS_OF(a) _mm512_castps_si512(a)
#define VB_FLOAT_OF(a) _mm512_castsi512_ps(a)
#define VB_AND_BITS(a, b) _mm512_and_si512(a, b)
#define VB_OR_BITS(a, b) _mm512_or_si512(a, b)
#include "kernels/simd/AvxMasked-inl.h"
