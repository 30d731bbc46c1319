// AVX-512-family backends, written once and included once per register width (no include
// guard, on purpose): avx512 (16 lanes, zmm), avx256 (8 lanes, ymm with AVX-512VL encodings
// and mask registers) and avx128 (4 lanes, xmm with AVX-512VL). Before including, define
//   VB_NS      namespace name           VB_PREFIX  intrinsic prefix (_mm512, _mm256, _mm)
//   VB_LANES   lane count               VB_FLOAT / VB_INT / VB_MASK  register and mask types
//   VB_IOTA    expression for 0, 1, ... VB_GATHER(base, idx)          gather expression
// Masks are AVX-512 mask registers: loop tails, selects and compress need no lookup table.
#include <immintrin.h>

#include <cstdint>

#include "kernels/CompressMethod.h"
#include "kernels/simd/TargetRegion.h"

#define VB_CAT2(a, b) a##b
#define VB_CAT(a, b) VB_CAT2(a, b)
#define VB_I(name) VB_CAT(VB_PREFIX, name)

VELOBENCH_BEGIN_TARGET(VB_NS)
namespace velobench::simd::VB_NS {

inline constexpr int kLanes = VB_LANES;
inline constexpr const char* kName = VELOBENCH_STR(VB_NS);
inline constexpr std::uint32_t kFullMask = (kLanes == 32) ? 0xFFFFFFFFu : ((1u << kLanes) - 1u);

struct Vf { VB_FLOAT v; };
struct Vi { VB_INT v; };
struct Mask { VB_MASK m; };

inline Vf loadF(const float* p) { return {VB_I(_loadu_ps)(p)}; }
inline Vi loadI(const std::int32_t* p) { return {VB_I(_loadu_epi32)(p)}; }
inline Vf loadF(const float* p, Mask m, Vf fallback) { return {VB_I(_mask_loadu_ps)(fallback.v, m.m, p)}; }
inline Vi loadI(const std::int32_t* p, Mask m, Vi fallback) { return {VB_I(_mask_loadu_epi32)(fallback.v, m.m, p)}; }
inline void storeF(float* p, Vf a) { VB_I(_storeu_ps)(p, a.v); }
inline void storeI(std::int32_t* p, Vi a) { VB_I(_storeu_epi32)(p, a.v); }
inline void storeF(float* p, Mask m, Vf a) { VB_I(_mask_storeu_ps)(p, m.m, a.v); }
inline void storeI(std::int32_t* p, Mask m, Vi a) { VB_I(_mask_storeu_epi32)(p, m.m, a.v); }
inline Vf setF(float a) { return {VB_I(_set1_ps)(a)}; }
inline Vi setI(std::int32_t a) { return {VB_I(_set1_epi32)(a)}; }
inline Vi iota() { return {VB_IOTA}; }
inline Vf gatherF(const float* base, Vi idx) { return {VB_GATHER(base, idx.v)}; }
inline float lane(Vf a, int i) { alignas(64) float t[kLanes]; VB_I(_storeu_ps)(t, a.v); return t[i]; }
inline std::int32_t lane(Vi a, int i) { alignas(64) std::int32_t t[kLanes]; VB_I(_storeu_epi32)(t, a.v); return t[i]; }

inline Vf operator+(Vf a, Vf b) { return {VB_I(_add_ps)(a.v, b.v)}; }
inline Vf operator-(Vf a, Vf b) { return {VB_I(_sub_ps)(a.v, b.v)}; }
inline Vf operator*(Vf a, Vf b) { return {VB_I(_mul_ps)(a.v, b.v)}; }
inline Vf operator/(Vf a, Vf b) { return {VB_I(_div_ps)(a.v, b.v)}; }
inline Vf fmadd(Vf a, Vf b, Vf c) { return {VB_I(_fmadd_ps)(a.v, b.v, c.v)}; }
inline Vf minF(Vf a, Vf b) { return {VB_I(_min_ps)(b.v, a.v)}; }
inline Vf maxF(Vf a, Vf b) { return {VB_I(_max_ps)(b.v, a.v)}; }
inline Vf absF(Vf a) { return {VB_I(_andnot_ps)(VB_I(_set1_ps)(-0.0f), a.v)}; }
inline Vf sqrtF(Vf a) { return {VB_I(_sqrt_ps)(a.v)}; }
inline Vi operator+(Vi a, Vi b) { return {VB_I(_add_epi32)(a.v, b.v)}; }
inline Vi bitsOf(Vf a) { return {VB_BITS_OF(a.v)}; }
inline Vf floatOf(Vi a) { return {VB_FLOAT_OF(a.v)}; }
inline Vi operator&(Vi a, Vi b) { return {VB_AND_BITS(a.v, b.v)}; }
inline Vi operator|(Vi a, Vi b) { return {VB_OR_BITS(a.v, b.v)}; }

inline Mask operator<(Vf a, Vf b) { return {VB_I(_cmp_ps_mask)(a.v, b.v, _CMP_LT_OQ)}; }
inline Mask operator<=(Vf a, Vf b) { return {VB_I(_cmp_ps_mask)(a.v, b.v, _CMP_LE_OQ)}; }
inline Mask operator>(Vf a, Vf b) { return {VB_I(_cmp_ps_mask)(a.v, b.v, _CMP_GT_OQ)}; }
inline Mask operator>(Vi a, Vi b) { return {VB_I(_cmpgt_epi32_mask)(a.v, b.v)}; }
inline Mask operator==(Vi a, Vi b) { return {VB_I(_cmpeq_epi32_mask)(a.v, b.v)}; }
inline Mask operator&(Mask a, Mask b) { return {VB_MASK(a.m & b.m)}; }
inline Mask operator|(Mask a, Mask b) { return {VB_MASK(a.m | b.m)}; }
inline Mask andNot(Mask a, Mask b) { return {VB_MASK(~a.m & b.m)}; }
inline Mask operator!(Mask a) { return {VB_MASK(~a.m & kFullMask)}; }
inline Vf select(Mask m, Vf a, Vf b) { return {VB_I(_mask_blend_ps)(m.m, b.v, a.v)}; }
inline Vi select(Mask m, Vi a, Vi b) { return {VB_I(_mask_blend_epi32)(m.m, b.v, a.v)}; }
inline std::uint32_t bits(Mask m) { return std::uint32_t(m.m) & kFullMask; }
inline bool any(Mask m) { return bits(m) != 0; }
inline bool none(Mask m) { return bits(m) == 0; }
inline int popcount(Mask m) { return __builtin_popcount(bits(m)); }
inline Mask firstN(int n) {
  return {VB_MASK(n >= kLanes ? kFullMask : (n <= 0 ? 0u : (1u << n) - 1u))};
}

// The horizontal minimum (the window searches' unions), by halves in registers (through memory it
// was a store and a chain of kLanes - 1 compares). The zero-masked forms: GCC 12's unmasked
// shuffles and extracts take an undefined operand that -Wuninitialized reports.
#if VB_LANES == 16
inline float hmin(Vf a) {
  constexpr __mmask16 all = 0xFFFF;
  __m512 m = _mm512_maskz_min_ps(all, a.v, _mm512_maskz_shuffle_f32x4(all, a.v, a.v, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm512_maskz_min_ps(all, m, _mm512_maskz_shuffle_f32x4(all, m, m, _MM_SHUFFLE(2, 3, 0, 1)));
  m = _mm512_maskz_min_ps(all, m, _mm512_maskz_permute_ps(all, m, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm512_maskz_min_ps(all, m, _mm512_maskz_permute_ps(all, m, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm512_cvtss_f32(m);
}
#elif VB_LANES == 8
inline float hmin(Vf a) {
  __m128 q = _mm_min_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1));
  q = _mm_min_ps(q, _mm_movehl_ps(q, q));
  return _mm_cvtss_f32(_mm_min_ss(q, _mm_shuffle_ps(q, q, 1)));
}
#else
inline float hmin(Vf a) {
  const __m128 q = _mm_min_ps(a.v, _mm_movehl_ps(a.v, a.v));
  return _mm_cvtss_f32(_mm_min_ss(q, _mm_shuffle_ps(q, q, 1)));
}
#endif

// Compress-store, every form worth comparing (velobench-kernels measures each on CompressStore-inl.h):
// vcompressps straight to memory (microcoded, slow on AMD Zen 4);
inline int compressStoreMemory(float* dst, Mask m, Vf a) { VB_I(_mask_compressstoreu_ps)(dst, m.m, a.v); return popcount(m); }
inline int compressStoreMemory(std::int32_t* dst, Mask m, Vi a) { VB_I(_mask_compressstoreu_epi32)(dst, m.m, a.v); return popcount(m); }
// compress into a zeroed register, then a full store (zero-masking: a false dependency on Zen 4/5);
inline int compressStoreZeroed(float* dst, Mask m, Vf a) { VB_I(_storeu_ps)(dst, VB_I(_maskz_compress_ps)(m.m, a.v)); return popcount(m); }
inline int compressStoreZeroed(std::int32_t* dst, Mask m, Vi a) { VB_I(_storeu_epi32)(dst, VB_I(_maskz_compress_epi32)(m.m, a.v)); return popcount(m); }
// compress merged into the source register, then a full store;
inline int compressStoreMerged(float* dst, Mask m, Vf a) { VB_I(_storeu_ps)(dst, VB_I(_mask_compress_ps)(a.v, m.m, a.v)); return popcount(m); }
inline int compressStoreMerged(std::int32_t* dst, Mask m, Vi a) { VB_I(_storeu_epi32)(dst, VB_I(_mask_compress_epi32)(a.v, m.m, a.v)); return popcount(m); }
// compress merged, then a masked store of exactly the selected count (no slack needed).
inline int compressStoreMasked(float* dst, Mask m, Vf a) {
  const int n = popcount(m);
  VB_I(_mask_storeu_ps)(dst, VB_MASK(firstN(n).m), VB_I(_mask_compress_ps)(a.v, m.m, a.v));
  return n;
}
inline int compressStoreMasked(std::int32_t* dst, Mask m, Vi a) {
  const int n = popcount(m);
  VB_I(_mask_storeu_epi32)(dst, VB_MASK(firstN(n).m), VB_I(_mask_compress_epi32)(a.v, m.m, a.v));
  return n;
}
// The form the kernels use: register compress with merge masking and a full store, fast on
// Intel and AMD alike (containers keep kLanes of slack).
inline int compressStore(float* dst, Mask m, Vf a) { return compressStoreMerged(dst, m, a); }
inline int compressStore(std::int32_t* dst, Mask m, Vi a) { return compressStoreMerged(dst, m, a); }

constexpr bool hasCompressMethod(CompressMethod m) {
  return m == CompressMethod::Default || m == CompressMethod::Memory || m == CompressMethod::RegZeroed ||
         m == CompressMethod::RegMerged || m == CompressMethod::RegMasked;
}
template <CompressMethod M, typename T, typename V>
inline int compressStoreAs(T* dst, Mask m, V a) {
  if constexpr (M == CompressMethod::Memory) return compressStoreMemory(dst, m, a);
  else if constexpr (M == CompressMethod::RegZeroed) return compressStoreZeroed(dst, m, a);
  else if constexpr (M == CompressMethod::RegMasked) return compressStoreMasked(dst, m, a);
  else return compressStoreMerged(dst, m, a);
}

}  // namespace velobench::simd::VB_NS
VELOBENCH_END_TARGET()

#undef VB_I
#undef VB_CAT
#undef VB_CAT2
#undef VB_NS
#undef VB_PREFIX
#undef VB_BITS_OF
#undef VB_FLOAT_OF
#undef VB_AND_BITS
#undef VB_OR_BITS
#undef VB_LANES
#undef VB_FLOAT
#undef VB_INT
#undef VB_MASK
#undef VB_IOTA
#undef VB_GATHER
