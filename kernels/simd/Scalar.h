#pragma once
// Scalar backend: one lane, the same interface as every other SIMD wrapper; the kernels are
// written once against it and compiled once per backend.
#include <bit>
#include <cmath>
#include <cstdint>

#include "kernels/CompressMethod.h"
#include "kernels/simd/TargetRegion.h"

VELOBENCH_BEGIN_TARGET(scalar)
namespace velobench::simd::scalar {

inline constexpr int kLanes = 1;
inline constexpr const char* kName = "scalar";

struct Vf { float v; };
struct Vi { std::int32_t v; };
struct Mask { bool m; };

inline Vf loadF(const float* p) { return {*p}; }
inline Vi loadI(const std::int32_t* p) { return {*p}; }
inline Vf loadF(const float* p, Mask m, Vf fallback) { return {m.m ? *p : fallback.v}; }
inline Vi loadI(const std::int32_t* p, Mask m, Vi fallback) { return {m.m ? *p : fallback.v}; }
inline void storeF(float* p, Vf a) { *p = a.v; }
inline void storeI(std::int32_t* p, Vi a) { *p = a.v; }
inline void storeF(float* p, Mask m, Vf a) { if (m.m) *p = a.v; }
inline void storeI(std::int32_t* p, Mask m, Vi a) { if (m.m) *p = a.v; }
inline Vf setF(float a) { return {a}; }
inline Vi setI(std::int32_t a) { return {a}; }
inline Vi iota() { return {0}; }
inline Vf gatherF(const float* base, Vi idx) { return {base[idx.v]}; }

inline Vf operator+(Vf a, Vf b) { return {a.v + b.v}; }
inline Vf operator-(Vf a, Vf b) { return {a.v - b.v}; }
inline Vf operator*(Vf a, Vf b) { return {a.v * b.v}; }
inline Vf operator/(Vf a, Vf b) { return {a.v / b.v}; }
inline Vf fmadd(Vf a, Vf b, Vf c) { return {std::fma(a.v, b.v, c.v)}; }
inline Vf minF(Vf a, Vf b) { return {b.v < a.v ? b.v : a.v}; }
inline Vf maxF(Vf a, Vf b) { return {a.v < b.v ? b.v : a.v}; }
inline Vf absF(Vf a) { return {std::fabs(a.v)}; }
inline Vf sqrtF(Vf a) { return {std::sqrt(a.v)}; }
inline Vi operator+(Vi a, Vi b) { return {a.v + b.v}; }
// The bits of a float as an integer and back (sort keys that carry an index in their low bits).
inline Vi bitsOf(Vf a) { return {std::bit_cast<std::int32_t>(a.v)}; }
inline Vf floatOf(Vi a) { return {std::bit_cast<float>(a.v)}; }
inline Vi operator&(Vi a, Vi b) { return {a.v & b.v}; }
inline Vi operator|(Vi a, Vi b) { return {a.v | b.v}; }

inline Mask operator<(Vf a, Vf b) { return {a.v < b.v}; }
inline Mask operator<=(Vf a, Vf b) { return {a.v <= b.v}; }
inline Mask operator>(Vf a, Vf b) { return {a.v > b.v}; }
inline Mask operator>(Vi a, Vi b) { return {a.v > b.v}; }
inline Mask operator==(Vi a, Vi b) { return {a.v == b.v}; }
inline Mask operator&(Mask a, Mask b) { return {a.m && b.m}; }
inline Mask operator|(Mask a, Mask b) { return {a.m || b.m}; }
inline Mask andNot(Mask a, Mask b) { return {!a.m && b.m}; }  // ~a & b
inline Mask operator!(Mask a) { return {!a.m}; }

inline Vf select(Mask m, Vf a, Vf b) { return {m.m ? a.v : b.v}; }
inline Vi select(Mask m, Vi a, Vi b) { return {m.m ? a.v : b.v}; }
inline bool any(Mask m) { return m.m; }
inline bool none(Mask m) { return !m.m; }
inline std::uint32_t bits(Mask m) { return m.m; }
inline Mask firstN(int n) { return {n > 0}; }

inline float hmin(Vf a) { return a.v; }
inline std::int32_t lane(Vi a, int) { return a.v; }
inline float lane(Vf a, int) { return a.v; }

// Compress-store: the forms this wrapper has. The per-vector form writes the lane and counts it
// when kept (branchless); Branchy and Branchless are whole loops (CompressStore-inl.h).
constexpr bool hasCompressMethod(CompressMethod m) {
  return m == CompressMethod::Default || m == CompressMethod::Branchy || m == CompressMethod::Branchless;
}
// Writes the selected lanes contiguously at dst and returns how many. May write kLanes values.
inline int compressStore(float* dst, Mask m, Vf a) { *dst = a.v; return m.m; }
inline int compressStore(std::int32_t* dst, Mask m, Vi a) { *dst = a.v; return m.m; }
template <CompressMethod M, typename T, typename V>
inline int compressStoreAs(T* dst, Mask m, V a) { return compressStore(dst, m, a); }

}  // namespace velobench::simd::scalar
VELOBENCH_END_TARGET()
