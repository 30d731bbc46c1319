#pragma once
// AVX2 + FMA backend: 8 lanes; masks are vectors; masked loads and stores with vmaskmov;
// compress-store emulated with a 256-entry permutation table and vpermps (paper figure 9),
// then a full-width store (the destination needs kLanes floats of slack).
#include <immintrin.h>

#include <array>
#include <cstdint>

#include "kernels/CompressMethod.h"
#include "kernels/simd/TargetRegion.h"

VELOBENCH_BEGIN_TARGET(avx2)
namespace velobench::simd::avx2 {

inline constexpr int kLanes = 8;
inline constexpr const char* kName = "avx2";

struct Vf { __m256 v; };
struct Vi { __m256i v; };
struct Mask { __m256 m; };
// Compares as the compiler's vector comparisons, not the intrinsics: GCC 12 turns a vblendvps
// into a select on the mask's sign and, from an intrinsic's mask, recomputes that sign with a
// vpcmpgtd before every select; from its own comparison it knows the mask is all ones or zeros.
// The same instructions otherwise (vcmpltps for a NaN is false, as _CMP_LT_OQ).
using CompareF = float __attribute__((vector_size(32)));
using CompareI = std::int32_t __attribute__((vector_size(32)));

inline Vf loadF(const float* p) { return {_mm256_loadu_ps(p)}; }
inline Vi loadI(const std::int32_t* p) { return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))}; }
inline void storeF(float* p, Vf a) { _mm256_storeu_ps(p, a.v); }
inline void storeI(std::int32_t* p, Vi a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a.v); }
inline Vf setF(float a) { return {_mm256_set1_ps(a)}; }
inline Vi setI(std::int32_t a) { return {_mm256_set1_epi32(a)}; }
inline Vi iota() { return {_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)}; }
inline Mask firstN(int n) { return {__m256(CompareI(_mm256_set1_epi32(n)) > CompareI(iota().v))}; }
inline Vf select(Mask m, Vf a, Vf b) { return {_mm256_blendv_ps(b.v, a.v, m.m)}; }
inline Vi select(Mask m, Vi a, Vi b) {
  return {_mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b.v), _mm256_castsi256_ps(a.v), m.m))};
}
inline std::uint32_t bits(Mask m) { return static_cast<std::uint32_t>(_mm256_movemask_ps(m.m)); }
inline Vf loadF(const float* p, Mask m, Vf fallback) { return select(m, Vf{_mm256_maskload_ps(p, _mm256_castps_si256(m.m))}, fallback); }
inline Vi loadI(const std::int32_t* p, Mask m, Vi fallback) {
  return select(m, Vi{_mm256_maskload_epi32(p, _mm256_castps_si256(m.m))}, fallback);
}
inline void storeF(float* p, Mask m, Vf a) { _mm256_maskstore_ps(p, _mm256_castps_si256(m.m), a.v); }
inline void storeI(std::int32_t* p, Mask m, Vi a) { _mm256_maskstore_epi32(p, _mm256_castps_si256(m.m), a.v); }
inline float lane(Vf a, int i) { alignas(32) float t[8]; _mm256_store_ps(t, a.v); return t[i]; }
inline std::int32_t lane(Vi a, int i) { alignas(32) std::int32_t t[8]; _mm256_store_si256(reinterpret_cast<__m256i*>(t), a.v); return t[i]; }
inline Vf gatherF(const float* base, Vi idx) { return {_mm256_i32gather_ps(base, idx.v, 4)}; }

inline Vf operator+(Vf a, Vf b) { return {_mm256_add_ps(a.v, b.v)}; }
inline Vf operator-(Vf a, Vf b) { return {_mm256_sub_ps(a.v, b.v)}; }
inline Vf operator*(Vf a, Vf b) { return {_mm256_mul_ps(a.v, b.v)}; }
inline Vf operator/(Vf a, Vf b) { return {_mm256_div_ps(a.v, b.v)}; }
inline Vf fmadd(Vf a, Vf b, Vf c) { return {_mm256_fmadd_ps(a.v, b.v, c.v)}; }
inline Vf minF(Vf a, Vf b) { return {_mm256_min_ps(b.v, a.v)}; }
inline Vf maxF(Vf a, Vf b) { return {_mm256_max_ps(b.v, a.v)}; }
inline Vf absF(Vf a) { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)}; }
inline Vf sqrtF(Vf a) { return {_mm256_sqrt_ps(a.v)}; }
inline Vi operator+(Vi a, Vi b) { return {_mm256_add_epi32(a.v, b.v)}; }
inline Vi bitsOf(Vf a) { return {_mm256_castps_si256(a.v)}; }
inline Vf floatOf(Vi a) { return {_mm256_castsi256_ps(a.v)}; }
inline Vi operator&(Vi a, Vi b) { return {_mm256_and_si256(a.v, b.v)}; }
inline Vi operator|(Vi a, Vi b) { return {_mm256_or_si256(a.v, b.v)}; }

inline Mask operator<(Vf a, Vf b) { return {__m256(CompareF(a.v) < CompareF(b.v))}; }
inline Mask operator<=(Vf a, Vf b) { return {__m256(CompareF(a.v) <= CompareF(b.v))}; }
inline Mask operator>(Vf a, Vf b) { return {__m256(CompareF(a.v) > CompareF(b.v))}; }
inline Mask operator>(Vi a, Vi b) { return {__m256(CompareI(a.v) > CompareI(b.v))}; }
inline Mask operator==(Vi a, Vi b) { return {__m256(CompareI(a.v) == CompareI(b.v))}; }
inline Mask operator&(Mask a, Mask b) { return {_mm256_and_ps(a.m, b.m)}; }
inline Mask operator|(Mask a, Mask b) { return {_mm256_or_ps(a.m, b.m)}; }
inline Mask andNot(Mask a, Mask b) { return {_mm256_andnot_ps(a.m, b.m)}; }
inline Mask operator!(Mask a) { return {_mm256_xor_ps(a.m, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))}; }
inline bool any(Mask m) { return bits(m) != 0; }
inline bool none(Mask m) { return bits(m) == 0; }

inline float hmin(Vf a) {
  __m128 t = _mm_min_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1));
  t = _mm_min_ps(t, _mm_movehl_ps(t, t));
  t = _mm_min_ss(t, _mm_shuffle_ps(t, t, 1));
  return _mm_cvtss_f32(t);
}

// For each 8-bit mask, the lane indices that move the selected lanes to the front.
struct CompressTable {
  alignas(32) std::array<std::array<std::int32_t, 8>, 256> permutation{};
  constexpr CompressTable() {
    for (int m = 0; m < 256; ++m) {
      int k = 0;
      for (int lane = 0; lane < 8; ++lane)
        if (m >> lane & 1) permutation[m][k++] = lane;
      for (; k < 8; ++k) permutation[m][k] = 0;
    }
  }
};
inline constexpr CompressTable kCompressTable{};

inline __m256i compressPermutation(std::uint32_t m) {
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompressTable.permutation[m].data()));
}
// Compress-store: one form, the table.
constexpr bool hasCompressMethod(CompressMethod m) { return m == CompressMethod::Default || m == CompressMethod::Table; }
inline int compressStore(float* dst, Mask m, Vf a) {
  const auto b = bits(m);
  _mm256_storeu_ps(dst, _mm256_permutevar8x32_ps(a.v, compressPermutation(b)));
  return __builtin_popcount(b);
}
inline int compressStore(std::int32_t* dst, Mask m, Vi a) {
  const auto b = bits(m);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), _mm256_permutevar8x32_epi32(a.v, compressPermutation(b)));
  return __builtin_popcount(b);
}

template <CompressMethod M, typename T, typename V>
inline int compressStoreAs(T* dst, Mask m, V a) { return compressStore(dst, m, a); }

}  // namespace velobench::simd::avx2
VELOBENCH_END_TARGET()
