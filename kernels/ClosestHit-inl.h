// The hit closest to a straight line among a plane's available hits, per backend (see
// KernelSet::closestHit): the search of the track-end extension and of the overlap seeds.
#include <cstdint>

#include "kernels/KernelSet.h"

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif

#if defined(VELOBENCH_CLOSEST_HIT_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_CLOSEST_HIT_INL_H_
#undef VELOBENCH_CLOSEST_HIT_INL_H_
#else
#define VELOBENCH_CLOSEST_HIT_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

template <bool Gated>
inline void closestHitScan(const float* x, const float* y, const float* z, const std::int32_t* available, int n, float fromX, float fromY,
                           float fromZ, float tx, float ty, const TimeGate* gate, s::Vf& best, s::Vi& bestJ) {
  const s::Vf ax = s::setF(fromX), ay = s::setF(fromY), az = s::setF(fromZ), vtx = s::setF(tx), vty = s::setF(ty);
  [[maybe_unused]] s::Vf gTime = s::setF(0.f), gZ = s::setF(0.f), gFlight = s::setF(0.f), gWindow = s::setF(0.f);
  if constexpr (Gated) {
    gTime = s::setF(gate->time);
    gZ = s::setF(gate->zBeam);
    gFlight = s::setF(gate->flightPerZ);
    gWindow = s::setF(gate->window);
  }
  auto step = [&](int j, s::Mask ok, s::Vf hx, s::Vf hy, s::Vf hz, s::Vf ht) {
    const s::Vf dz = hz - az;
    const s::Vf dx = s::fmadd(vtx, dz, ax - hx), dy = s::fmadd(vty, dz, ay - hy);
    const s::Vf scatter = s::fmadd(dx, dx, dy * dy);
    s::Mask better = ok & (scatter < best);
    if constexpr (Gated) better = better & (s::absF(ht - s::fmadd(hz - gZ, gFlight, gTime)) < gWindow);
    best = s::select(better, scatter, best);
    bestJ = s::select(better, s::iota() + s::setI(j), bestJ);
  };
  // Full vectors with plain loads, then the tail masked: the hit arrays have no slack past
  // their end.
  int j = 0;
  for (; j + s::kLanes <= n; j += s::kLanes) {
    const s::Mask ok = s::loadI(available + j) == s::setI(1);
    if (s::any(ok)) step(j, ok, s::loadF(x + j), s::loadF(y + j), s::loadF(z + j), Gated ? s::loadF(gate->t + j) : s::setF(0.f));
  }
  if (j < n) {
    const s::Mask tail = s::firstN(n - j);
    const s::Mask ok = tail & (s::loadI(available + j, tail, s::setI(0)) == s::setI(1));
    if (s::any(ok))
      step(j, ok, s::loadF(x + j, tail, s::setF(0.f)), s::loadF(y + j, tail, s::setF(0.f)), s::loadF(z + j, tail, s::setF(0.f)),
           Gated ? s::loadF(gate->t + j, tail, s::setF(0.f)) : s::setF(0.f));
  }
}

inline int closestHit(const float* x, const float* y, const float* z, const std::int32_t* available, int n, float fromX, float fromY,
                      float fromZ, float tx, float ty, float maxScatter, const TimeGate* gate) {
  s::Vf best = s::setF(maxScatter);
  s::Vi bestJ = s::setI(-1);
  if (gate) closestHitScan<true>(x, y, z, available, n, fromX, fromY, fromZ, tx, ty, gate, best, bestJ);
  else closestHitScan<false>(x, y, z, available, n, fromX, fromY, fromZ, tx, ty, gate, best, bestJ);
  // Most searches find nothing (96% of the end extension's on the MDF events).
  if (s::none(best < s::setF(maxScatter))) return -1;
  // The lanes stored once (not a store per lane read): the closest, the lowest index among ties.
  alignas(64) float laneBest[s::kLanes];
  alignas(64) std::int32_t laneJ[s::kLanes];
  s::storeF(laneBest, best);
  s::storeI(laneJ, bestJ);
  float m = maxScatter;
  int index = -1;
  for (int l = 0; l < s::kLanes; ++l)
    if (laneBest[l] < m || (laneBest[l] == m && index >= 0 && laneJ[l] < index)) {
      m = laneBest[l];
      index = laneJ[l];
    }
  return index;
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
