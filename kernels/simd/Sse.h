#pragma once
// SSE4.2 backend: 4 lanes; masks are vectors; compress-store emulated with a 16-entry shuffle
// table and a full-width store (the destination needs kLanes floats of slack). SSE has no FMA:
// fmadd is a multiply and an add, rounded twice, so a few triplets whose scatter sits at a cut
// come out differently from the fused backends (tests/reco/BackendAgreementTest.cpp counts them).
#include <immintrin.h>

#include <array>
#include <cstdint>

#include "kernels/CompressMethod.h"
#include "kernels/simd/TargetRegion.h"

VELOBENCH_BEGIN_TARGET(sse)
namespace velobench::simd::sse {

inline constexpr int kLanes = 4;
inline constexpr const char* kName = "sse";

struct Vf { __m128 v; };
struct Vi { __m128i v; };
struct Mask { __m128 m; };
// Compares as the compiler's vector comparisons: from an intrinsic's mask GCC 12 recomputes the
// sign that blendvps selects on with a pcmpgtd before every select (Avx2.h).
using CompareF = float __attribute__((vector_size(16)));
using CompareI = std::int32_t __attribute__((vector_size(16)));

inline Vf loadF(const float* p) { return {_mm_loadu_ps(p)}; }
inline Vi loadI(const std::int32_t* p) { return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))}; }
inline void storeF(float* p, Vf a) { _mm_storeu_ps(p, a.v); }
inline void storeI(std::int32_t* p, Vi a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
inline Vf setF(float a) { return {_mm_set1_ps(a)}; }
inline Vi setI(std::int32_t a) { return {_mm_set1_epi32(a)}; }
inline Vi iota() { return {_mm_setr_epi32(0, 1, 2, 3)}; }
inline Mask firstN(int n) { return {__m128(CompareI(_mm_set1_epi32(n)) > CompareI(_mm_setr_epi32(0, 1, 2, 3)))}; }
inline Vf select(Mask m, Vf a, Vf b) { return {_mm_blendv_ps(b.v, a.v, m.m)}; }
inline Vi select(Mask m, Vi a, Vi b) { return {_mm_castps_si128(_mm_blendv_ps(_mm_castsi128_ps(b.v), _mm_castsi128_ps(a.v), m.m))}; }
inline std::uint32_t bits(Mask m) { return static_cast<std::uint32_t>(_mm_movemask_ps(m.m)); }
inline float lane(Vf a, int i) { alignas(16) float t[4]; _mm_store_ps(t, a.v); return t[i]; }
inline std::int32_t lane(Vi a, int i) { alignas(16) std::int32_t t[4]; _mm_store_si128(reinterpret_cast<__m128i*>(t), a.v); return t[i]; }

// SSE has no masked loads and stores. A full mask (every vector but a loop's last) is a plain
// load or store. A partial one touches only its lanes, element by element into registers: filling
// a stack copy lane by lane and reading it back whole stalls on store forwarding (4 narrow stores
// cannot forward to one wide load), which made the compress and atan2 kernels 10-20 times slower
// than their lanes allow.
inline Vf loadF(const float* p, Mask m, Vf fallback) {
  const auto b = bits(m);
  if (b == 0xF) return loadF(p);
  const Vf f = fallback;
  return {_mm_setr_ps(b & 1 ? p[0] : lane(f, 0), b & 2 ? p[1] : lane(f, 1), b & 4 ? p[2] : lane(f, 2), b & 8 ? p[3] : lane(f, 3))};
}
inline Vi loadI(const std::int32_t* p, Mask m, Vi fallback) {
  const auto b = bits(m);
  if (b == 0xF) return loadI(p);
  const Vi f = fallback;
  return {_mm_setr_epi32(b & 1 ? p[0] : lane(f, 0), b & 2 ? p[1] : lane(f, 1), b & 4 ? p[2] : lane(f, 2), b & 8 ? p[3] : lane(f, 3))};
}
inline void storeF(float* p, Mask m, Vf a) {
  const auto b = bits(m);
  if (b == 0xF) return storeF(p, a);
  for (int i = 0; i < 4; ++i)
    if (b >> i & 1) p[i] = lane(a, i);
}
inline void storeI(std::int32_t* p, Mask m, Vi a) {
  const auto b = bits(m);
  if (b == 0xF) return storeI(p, a);
  for (int i = 0; i < 4; ++i)
    if (b >> i & 1) p[i] = lane(a, i);
}
inline Vf gatherF(const float* base, Vi idx) {
  alignas(16) std::int32_t k[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(k), idx.v);
  return {_mm_setr_ps(base[k[0]], base[k[1]], base[k[2]], base[k[3]])};
}

inline Vf operator+(Vf a, Vf b) { return {_mm_add_ps(a.v, b.v)}; }
inline Vf operator-(Vf a, Vf b) { return {_mm_sub_ps(a.v, b.v)}; }
inline Vf operator*(Vf a, Vf b) { return {_mm_mul_ps(a.v, b.v)}; }
inline Vf operator/(Vf a, Vf b) { return {_mm_div_ps(a.v, b.v)}; }
inline Vf fmadd(Vf a, Vf b, Vf c) { return {_mm_add_ps(_mm_mul_ps(a.v, b.v), c.v)}; }
inline Vf minF(Vf a, Vf b) { return {_mm_min_ps(b.v, a.v)}; }
inline Vf maxF(Vf a, Vf b) { return {_mm_max_ps(b.v, a.v)}; }
inline Vf absF(Vf a) { return {_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)}; }
inline Vf sqrtF(Vf a) { return {_mm_sqrt_ps(a.v)}; }
inline Vi operator+(Vi a, Vi b) { return {_mm_add_epi32(a.v, b.v)}; }
inline Vi bitsOf(Vf a) { return {_mm_castps_si128(a.v)}; }
inline Vf floatOf(Vi a) { return {_mm_castsi128_ps(a.v)}; }
inline Vi operator&(Vi a, Vi b) { return {_mm_and_si128(a.v, b.v)}; }
inline Vi operator|(Vi a, Vi b) { return {_mm_or_si128(a.v, b.v)}; }

inline Mask operator<(Vf a, Vf b) { return {__m128(CompareF(a.v) < CompareF(b.v))}; }
inline Mask operator<=(Vf a, Vf b) { return {__m128(CompareF(a.v) <= CompareF(b.v))}; }
inline Mask operator>(Vf a, Vf b) { return {__m128(CompareF(a.v) > CompareF(b.v))}; }
inline Mask operator>(Vi a, Vi b) { return {__m128(CompareI(a.v) > CompareI(b.v))}; }
inline Mask operator==(Vi a, Vi b) { return {__m128(CompareI(a.v) == CompareI(b.v))}; }
inline Mask operator&(Mask a, Mask b) { return {_mm_and_ps(a.m, b.m)}; }
inline Mask operator|(Mask a, Mask b) { return {_mm_or_ps(a.m, b.m)}; }
inline Mask andNot(Mask a, Mask b) { return {_mm_andnot_ps(a.m, b.m)}; }
inline Mask operator!(Mask a) { return {_mm_xor_ps(a.m, _mm_castsi128_ps(_mm_set1_epi32(-1)))}; }
inline bool any(Mask m) { return bits(m) != 0; }
inline bool none(Mask m) { return bits(m) == 0; }

inline float hmin(Vf a) {
  __m128 t = _mm_min_ps(a.v, _mm_movehl_ps(a.v, a.v));
  t = _mm_min_ss(t, _mm_shuffle_ps(t, t, 1));
  return _mm_cvtss_f32(t);
}

// Byte shuffles that move the selected 32-bit lanes to the front (paper figure 9, 4 lanes).
struct CompressTable {
  alignas(16) std::array<std::array<std::uint8_t, 16>, 16> shuffle{};
  constexpr CompressTable() {
    for (int m = 0; m < 16; ++m) {
      int k = 0;
      for (int lane = 0; lane < 4; ++lane)
        if (m >> lane & 1) {
          for (int b = 0; b < 4; ++b) shuffle[m][4 * k + b] = std::uint8_t(4 * lane + b);
          ++k;
        }
      for (; k < 4; ++k)
        for (int b = 0; b < 4; ++b) shuffle[m][4 * k + b] = 0x80;
    }
  }
};
inline constexpr CompressTable kCompressTable{};

inline __m128i compressLanes(std::uint32_t m, __m128i a) {
  return _mm_shuffle_epi8(a, _mm_load_si128(reinterpret_cast<const __m128i*>(kCompressTable.shuffle[m].data())));
}

// Compress-store: one form, the table.
constexpr bool hasCompressMethod(CompressMethod m) { return m == CompressMethod::Default || m == CompressMethod::Table; }
inline int compressStore(float* dst, Mask m, Vf a) {
  const auto b = bits(m);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), compressLanes(b, _mm_castps_si128(a.v)));
  return __builtin_popcount(b);
}
inline int compressStore(std::int32_t* dst, Mask m, Vi a) {
  const auto b = bits(m);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(dst), compressLanes(b, a.v));
  return __builtin_popcount(b);
}
template <CompressMethod M, typename T, typename V>
inline int compressStoreAs(T* dst, Mask m, V a) { return compressStore(dst, m, a); }

}  // namespace velobench::simd::sse
VELOBENCH_END_TARGET()
