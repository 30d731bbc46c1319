// Tracking per backend (see Tracking.h for the algorithm), compiled in the generated
// reco/backends/<name>.cpp for the backend VELOBENCH_TARGET names. Lanes are P1 hits in the
// seeding and track candidates in the extension; hits of a plane are broadcast one at a time.
// Hot loops allocate nothing: every container is reused.
#include <x86intrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "kernels/BlockedBounds-inl.h"
#include "kernels/CandidateCounts.h"
#include "kernels/CompressStore-inl.h"
#include "kernels/FastAtan2-inl.h"
#include "kernels/NearestPhi-inl.h"
#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif
#include "reco/EventHits.h"
#include "reco/ExtensionHitSharing.h"
#include "reco/PhiRanges.h"
#include "reco/SeedAcceptance.h"
#include "reco/Tracking.h"
#include "reco/TrackTime.h"

#if defined(VELOBENCH_TRACKING_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_TRACKING_INL_H_
#undef VELOBENCH_TRACKING_INL_H_
#else
#define VELOBENCH_TRACKING_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;

inline void computePhi(EventHits& hits) {
  reservePhi(hits);
  atan2Array(hits.y.data(), hits.x.data(), hits.phi.data(), static_cast<int>(hits.size()));
  trimPhi(hits);
}

// Removes the hits flagged in p.used (and clears the flags): the compress-store kernel
// (kernels/CompressStore-inl.h), in place; with times, their column goes the same way.
template <bool Timed>
inline void removeUsedHits(PlaneHits& p) {
  if constexpr (Timed) {
    for (int i = 0, k = 0; i < p.n; i += s::kLanes) {
      const s::Mask tail = s::firstN(p.n - i);
      const s::Mask keep = tail & (s::loadI(p.used.get() + i, tail, s::setI(1)) == s::setI(0));
      k += s::compressStore(p.t.get() + k, keep, s::loadF(p.t.get() + i, tail, s::setF(0.f)));
    }
  }
  const int k = compressHitsWith<CompressMethod::Default>(std::as_const(p).columns(), p.used.get(), p.n, p.columns());
  for (int i = 0; i < p.n; ++i) p.used[i] = 0;
  const bool removed = k != p.n;
  p.n = k;
  if (removed) indexPhiBlocks(p);
}

// The bounds of a module [from, to) of a sorted plane from its blocks' index (indexPhiBlocks):
// the vector count of blockedBound (kernels/BlockedBounds-inl.h), the same index as the binary
// search of WholeModuleBounds, which a plane indexed for another n takes.
struct BlockedModuleBounds {
  const float* phi;
  int from, to;
  const float* last;  // the module's block ends, `blocks` of them; null: not indexed
  int blocks;
  int lower(float v) const { return last ? from + blockedBound<false>(phi + from, to - from, last, blocks, v) : WholeModuleBounds{phi, from, to}.lower(v); }
  int upper(float v) const { return last ? from + blockedBound<true>(phi + from, to - from, last, blocks, v) : WholeModuleBounds{phi, from, to}.upper(v); }
};
inline BlockedModuleBounds blockedModuleBounds(const PlaneHits& p, int module, int from, int to) {
  const bool indexed = p.blocksFor == p.n;
  return {p.phi.get(), from, to, indexed ? p.blockLastPhi.get() + p.blockFrom[module] : nullptr,
          indexed ? p.blockFrom[module + 1] - p.blockFrom[module] : 0};
}

// The lanes' line through (x, y, z) with slopes (tx, ty): its beam point and signed flight time
// per mm of z, its direction judged at z, as events/FlightTime.h's lineFrame.
struct LaneTimeFrame {
  s::Vf zBeam, flightPerZ;
  s::Vf beamTime(s::Vf z, s::Vf t) const { return t - (z - zBeam) * flightPerZ; }
  s::Vf timeAt(s::Vf z, s::Vf beamT) const { return s::fmadd(z - zBeam, flightPerZ, beamT); }
};
inline LaneTimeFrame laneTimeFrame(s::Vf x, s::Vf y, s::Vf z, s::Vf tx, s::Vf ty) {
  const s::Vf t2 = s::fmadd(tx, tx, ty * ty);
  const s::Vf zb = s::minF(s::maxF(z - s::fmadd(x, tx, y * ty) / s::maxF(t2, s::setF(1e-12f)), s::setF(-kMaxBeamZ)), s::setF(kMaxBeamZ));
  const s::Vf flight = s::sqrtF(t2 + s::setF(1.f)) * s::setF(1.f / kSpeedOfLight);
  const s::Mask backward = s::select(s::absF(zb) > s::setF(kLuminousHalfLength), s::setF(0.f), zb) > z;  // fliesForward
  return {zb, s::select(backward, s::setF(0.f) - flight, flight)};
}

// A plane is searched with windows by the seeding when it holds params.windowMinHits hits or
// more, by the extension from params.extensionWindowMinHits (below, the sort by phi and the
// windows cost more than the scan saves; the extension's windows, one per vector of candidates
// and module, pay from more hits than the seeding's sorted pairs). Both are given for 16 lanes: a
// backend of fewer scans a plane with more vectors, so the windows pay from fewer hits, in
// proportion down to 8 lanes (measured, docs/tuning.md; below 8 the same as 8, so that minimum
// bias keeps the paper's scans). The sort by phi the windows need costs the same per hit on every
// backend, while what they save on a plane grows with its neighbours' hits (each searches the
// other) over the lanes: a plane is sorted where it holds its threshold and it or a neighbour
// holds 24 hits per lane, up to the lower threshold as given (192 from 8 lanes, 96 with 4, 24 with
// 1). That only moves the 8-lane backends: their minimum-bias planes of 96 to 191 hits beside
// planes as small are scanned whole, while Upgrade 2's outer planes, beside large ones, are still
// sorted (docs/tuning.md). A sorted plane is searched with windows while it holds the threshold
// (the planes shrink as their hits are taken).
inline int windowThreshold(int minHitsFor16Lanes) { return minHitsFor16Lanes * std::max(s::kLanes, 8) / 16; }
// The seeding's threshold for 16 lanes: with hit times, where windowMinHitsTimed is lower (a
// timed compare costs about twice an untimed one, so the windows pay from fewer hits).
template <bool Timed>
inline int seedingWindowMinHits(const TrackingParameters& params) {
  return Timed ? std::min(params.windowMinHits, params.windowMinHitsTimed) : params.windowMinHits;
}
template <bool Timed>
inline bool loadedByPhi(const EventHits& hits, int plane, const TrackingParameters& params) {
  auto size = [&](int q) { return q < 0 || q >= kNumPlanes ? 0 : int(hits.planePrefix[q + 1] - hits.planePrefix[q]); };
  const int least = std::min(seedingWindowMinHits<Timed>(params), params.extensionWindowMinHits);
  return size(plane) >= windowThreshold(least) && std::max({size(plane - 1), size(plane), size(plane + 1)}) >= least * std::min(s::kLanes, 8) / 8;
}
template <bool Timed>
inline bool searchedByWindows(const PlaneHits& p, const TrackingParameters& params) {
  return p.byPhi && p.n >= windowThreshold(seedingWindowMinHits<Timed>(params));
}
inline bool extendedByWindows(const PlaneHits& p, const TrackingParameters& params) {
  return p.byPhi && p.n >= windowThreshold(params.extensionWindowMinHits);
}
// Whether the plane, once loaded, will be extended into with windows.
template <bool Timed>
inline bool extendedByWindows(const EventHits& hits, int plane, const TrackingParameters& params) {
  return loadedByPhi<Timed>(hits, plane, params) && int(hits.planePrefix[plane + 1] - hits.planePrefix[plane]) >= windowThreshold(params.extensionWindowMinHits);
}

// The union over a vector's lanes of the phis a hit may have: lo > hi while no lane is in.
struct PhiWindow {
  float lo = 1e30f, hi = -1e30f;
  [[gnu::always_inline]] void add(s::Mask valid, s::Vf low, s::Vf high) {
    lo = std::min(lo, s::hmin(s::select(valid, low, s::setF(1e30f))));
    hi = std::max(hi, -s::hmin(s::select(valid, s::setF(0.f) - high, s::setF(1e30f))));
  }
};

// Widens w by every phi a hit within `reach` (mm) of each valid lane's line can have at a z in
// [zMin, zMax]: the angle under which a circle holding the line's segment there and the reach is
// seen from the beam axis, around the segment's middle, with a margin for the fast atan2. A hit
// outside cannot pass a scatter cut of reach^2, so a search over the window is exact.
struct LanePhiWindow {
  s::Vf centre, half;  // [centre - half, centre + half]; half 10 where every phi is
  s::Mask none;        // the circle lies inside the radius of the module's innermost hit: no hit in reach
};
[[gnu::always_inline]] inline LanePhiWindow phiWindowOfReach(s::Vf x1, s::Vf y1, s::Vf z1, s::Vf tx, s::Vf ty, float zMin, float zMax,
                                                              float reach, float rMin = 0.f) {
  const s::Vf dz = s::setF(0.5f * (zMin + zMax)) - z1;
  const s::Vf xm = s::fmadd(tx, dz, x1), ym = s::fmadd(ty, dz, y1);
  const s::Vf radius = s::sqrtF(s::fmadd(tx, tx, ty * ty)) * s::setF(0.5f * (zMax - zMin)) + s::setF(reach * 1.001f + 1e-4f);
  const s::Vf r2 = s::fmadd(xm, xm, ym * ym), radius2 = radius * radius;
  // The angle is atan(radius / sqrt(r2 - radius2)); its tangent, never smaller, is the half-width
  // (a window a little wider, where it is wide, is as exact), without the atan2's polynomial.
  const s::Vf tangent = radius / s::sqrtF(s::maxF(r2 - radius2, s::setF(0.f)));
  const s::Vf half = s::select(r2 > radius2, s::minF(tangent + s::setF(1e-3f), s::setF(10.f)),
                               s::setF(10.f));  // the beam axis within reach: every phi
  // A hit at radius rho is at least rho - |m| from the circle's middle m: none is within the
  // circle where |m| + radius < rMin (1 um of slack for rounding).
  const s::Vf inner = s::setF(rMin - 1e-3f) - radius;
  return {fastAtan2(ym, xm), half, (inner > s::setF(0.f)) & (r2 < inner * inner)};
}
[[gnu::always_inline]] inline void widenByReach(PhiWindow& w, s::Mask valid, s::Vf x1, s::Vf y1, s::Vf z1, s::Vf tx, s::Vf ty, float zMin,
                                                float zMax, float reach, float rMin) {
  const LanePhiWindow lw = phiWindowOfReach(x1, y1, z1, tx, ty, zMin, zMax, reach, rMin);
  w.add(s::andNot(lw.none, valid), lw.centre - lw.half, lw.centre + lw.half);
}

inline void appendHit(TrackPool& pool, int row, int nHits, std::int32_t hit) {
  if (nHits < kMaxTrackHits) pool.row(row)[nHits] = hit;
}

// The best triplet of each lane from its N pair candidates' best third hits: one chain would
// have kept the first (j, k) in scan order (j, then k) at the smallest scatter: a later k wins
// with a smaller scatter, or an equal one at a smaller j.
template <int N>
inline void storeBestTriplets(const s::Vf (&best)[N], const s::Vi (&bestJ)[N], const s::Vi (&p0)[N], s::Mask tail, s::Vf maxScatter,
                              SeedChoices& sc, int i) {
  s::Vf bestAll = best[0];
  s::Vi bestJAll = bestJ[0], bestI0 = s::select(best[0] < s::setF(1e30f), p0[0], s::setI(0));
  for (int k = 1; k < N; ++k) {
    const s::Mask wins = (best[k] < bestAll) | ((best[k] <= bestAll) & (bestJAll > bestJ[k]) & (best[k] < s::setF(1e30f)));
    bestAll = s::select(wins, best[k], bestAll);
    bestJAll = s::select(wins, bestJ[k], bestJAll);
    bestI0 = s::select(wins, p0[k], bestI0);
  }
  const s::Mask accept = tail & (bestAll < maxScatter);
  s::storeF(sc.scatter.get() + i, s::select(accept, bestAll, s::setF(kNoSeedScatter)));
  s::storeI(sc.p0.get() + i, bestI0);
  s::storeI(sc.p2.get() + i, bestJAll);
}

// The third-hit search of the pairs staged by bestTriplets (SeedPairs), in vectors of pairs
// whose windows are close: the pairs ordered by their window's middle in phi (a counting sort
// on kPairPhiBins bins), those with a window wider than kWidePairWindow after the others (a
// vector's union spans its pairs' middles and twice its widest), the ones that see every phi
// last. Each lane keeps its pair's least scatter at the lowest index of the hits it scans in
// order, which hold every hit its cut can take: the same best as the vector of P1 hits finds.
inline constexpr int kPairPhiBins = 128;
// The pairs bestTriplets searches as the vector of P1 hits (rad): windows within this of the
// vector's P1 phis, and vectors of P1 hits that span at most kMaxDirectP1Span. Measured at K = 8
// overlays, seeding time against staging every pair: 0.99 with (0.05, 0.5), half the pairs
// searched here; 0.93-0.95 from (0.1, 1) to (0.2, 2) and with no span limit; 1.02 with (0.03, 0.3).
inline constexpr float kDirectPairMargin = 0.2f, kMaxDirectP1Span = 2.f;
inline constexpr float kWidePairWindow = 0.1f;  // rad, half-width
template <bool Timed>
inline void searchSortedPairs(const PlaneHits& p2, const TrackingParameters& params, SeedPairs& pairs) {
  constexpr float kPi = 3.14159265f;
  const int n = pairs.n;
  auto& start = pairs.bucketStart;
  start.assign(2 * kPairPhiBins + 2, 0);
  for (int q = 0; q < n; ++q) {
    const float half = std::max(pairs.half0[q], pairs.half1[q]);
    // Clamped as a float first (a NaN to 0), so that the conversion is defined.
    const float place = (pairs.centre0[q] + kPi) * (kPairPhiBins / (2 * kPi));
    const int bin = place > 0.f ? static_cast<int>(std::min(place, float(kPairPhiBins - 1))) : 0;
    // Narrow by the middle, then the wide ones by the middle, then those that see every phi.
    pairs.key[q] = half <= kWidePairWindow && std::abs(pairs.centre0[q]) <= 4.f ? bin : half < kPi ? kPairPhiBins + bin : 2 * kPairPhiBins;
    ++start[pairs.key[q] + 1];
  }
  for (int b = 0; b <= 2 * kPairPhiBins; ++b) start[b + 1] += start[b];
  for (int q = 0; q < n; ++q) pairs.order[start[pairs.key[q]]++] = q;
  const int split2 = firstOfSecondModule(p2);
  [[maybe_unused]] const s::Vf window = s::setF(params.timeWindow);
  for (int v = 0; v < n; v += s::kLanes) {
    const s::Mask tail = s::firstN(n - v);
    const s::Vi idx = s::loadI(pairs.order.get() + v, tail, s::setI(0));
    const s::Vf x1 = s::gatherF(pairs.x1.get(), idx), y1 = s::gatherF(pairs.y1.get(), idx), z1 = s::gatherF(pairs.z1.get(), idx);
    const s::Vf tx = s::gatherF(pairs.tx.get(), idx), ty = s::gatherF(pairs.ty.get(), idx);
    [[maybe_unused]] LaneTimeFrame frame{s::setF(0.f), s::setF(0.f)};
    [[maybe_unused]] s::Vf tPair = s::setF(0.f);
    if constexpr (Timed) {
      frame = {s::gatherF(pairs.zBeam.get(), idx), s::gatherF(pairs.flightPerZ.get(), idx)};
      tPair = s::gatherF(pairs.tPair.get(), idx);
    }
    PhiRanges thirds;
    for (int m = 0; m < 2; ++m) {
      const s::Vf centre = s::gatherF((m ? pairs.centre1 : pairs.centre0).get(), idx), half = s::gatherF((m ? pairs.half1 : pairs.half0).get(), idx);
      PhiWindow w;
      w.add(tail & (half > s::setF(-0.5f)), centre - half, centre + half);
      if (w.lo <= w.hi) addPhiRangesWith(thirds, blockedModuleBounds(p2, m, m ? split2 : 0, m ? p2.n : split2), w.lo, w.hi);
    }
    // Two chains of compares, over the even and the odd places of the scan (one chain is bound by
    // the compare's latency), merged after: the lower index wins among equal scatters. The lanes
    // past the pairs start at -1, which no scatter beats (they are not stored), so the scan needs
    // no mask.
    const s::Vf unbeaten = s::select(tail, s::setF(1e30f), s::setF(-1.f));
    s::Vf best[2] = {unbeaten, unbeaten};
    s::Vi bestJ[2] = {s::setI(0), s::setI(0)};
    auto step = [&](int j, s::Vi jv, int chain) {
      const s::Vf x2 = s::setF(p2.x[j]), y2 = s::setF(p2.y[j]), dz2 = s::setF(p2.z[j]) - z1;
      const s::Vf ex = x1 - x2, ey = y1 - y2;
      const s::Vf dx = s::fmadd(tx, dz2, ex), dy = s::fmadd(ty, dz2, ey);
      const s::Vf scatter = s::fmadd(dx, dx, dy * dy);
      s::Mask better = scatter < best[chain];
      if constexpr (Timed) better = better & (s::absF(s::setF(p2.t[j]) - frame.timeAt(s::setF(p2.z[j]), tPair)) < window);
      best[chain] = s::select(better, scatter, best[chain]);
      bestJ[chain] = s::select(better, jv, bestJ[chain]);
    };
    for (int q = 0; q < thirds.count; ++q) {
      int j = thirds.begin[q];
      // The indices as vectors counted along (scanThirds in bestTriplets).
      s::Vi jEven = s::setI(j), jOdd = jEven + s::setI(1);
      for (; j + 1 < thirds.end[q]; j += 2, jEven = jEven + s::setI(2), jOdd = jOdd + s::setI(2)) {
        step(j, jEven, 0);
        step(j + 1, jOdd, 1);
      }
      if (j < thirds.end[q]) step(j, jEven, 0);
    }
    const s::Mask odd = (best[1] < best[0]) | ((best[1] <= best[0]) & (bestJ[0] > bestJ[1]));
    const s::Vf bestOfBoth = s::select(odd, best[1], best[0]);
    const s::Vi bestJOfBoth = s::select(odd, bestJ[1], bestJ[0]);
    alignas(64) float laneBest[s::kLanes];
    alignas(64) std::int32_t laneJ[s::kLanes];
    s::storeF(laneBest, bestOfBoth);
    s::storeI(laneJ, bestJOfBoth);
    for (int l = 0; l < s::kLanes && v + l < n; ++l) {
      const std::int32_t slot = pairs.slot[pairs.order[v + l]];
      pairs.bestScatter[slot] = laneBest[l];
      pairs.bestJ[slot] = laneJ[l];
    }
  }
}

// Seeding core, one round: every hit of p1 with its N nearest p0 hits in phi as pair
// candidates, the triplet of least scatter over all p2 hits, kept under maxScatterSeeding.
// Timed: a pair's beam times agree within the time window, and the third hit's with the pair's
// mean, on the pair's line (a few more operations and one mask per candidate).
// Windowed (planes of window_min_hits or more, each module sorted by phi): the pair candidates come
// from the P0 hits within N places of the vector's P1 phis (addNearestRanges); each pair's third
// hits lie in its window (phiWindowOfReach: the P2 hits that can pass the scatter cut). The pairs
// whose windows lie near the vector's P1 phis are searched by the vector over the union of their
// windows, the others staged and searched ordered by their windows (searchSortedPairs): the same
// triplets as the whole plane gives.
template <int N, bool Timed, bool Windowed>
void bestTriplets(const PlaneHits& p0, const PlaneHits& p1, const PlaneHits& p2, const TrackingParameters& params, SeedChoices& sc) {
  const s::Vf maxScatter = s::setF(params.maxScatterSeeding);
  const s::Vf window = s::setF(params.timeWindow);
  // P2 searched by windows: the pairs near their P1 phis here, the others staged (searchSortedPairs).
  const bool pairsSorted = Windowed && searchedByWindows<Timed>(p2, params);
  if (pairsSorted) {
    sc.pairs.reserve(std::size_t(N) * std::size_t(p1.n));
    sc.pairs.n = 0;
  }
  const bool p0ByWindows = Windowed && searchedByWindows<Timed>(p0, params);
  const int split0 = p0ByWindows ? firstOfSecondModule(p0) : 0, split2 = pairsSorted ? firstOfSecondModule(p2) : 0;
  for (int i = 0; i < p1.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(p1.n - i);
    const s::Vf x1 = s::loadF(p1.x.get() + i, tail, s::setF(0.f));
    const s::Vf y1 = s::loadF(p1.y.get() + i, tail, s::setF(0.f));
    const s::Vf z1 = s::loadF(p1.z.get() + i, tail, s::setF(0.f));
    const s::Vf phi1 = s::loadF(p1.phi.get() + i, tail, s::setF(0.f));
    PhiWindow span1;  // of the vector's P1 hits, for the windows only
    if (p0ByWindows || pairsSorted) span1.add(tail, phi1, phi1);
    PhiCandidates<N> cand;
    if (p0ByWindows) {
      cand = noPhiCandidates<N>(p0.n);
      PhiRanges r;
      addNearestRangesWith(r, blockedModuleBounds(p0, 0, 0, split0), span1.lo, span1.hi, N);
      addNearestRangesWith(r, blockedModuleBounds(p0, 1, split0, p0.n), span1.lo, span1.hi, N);
      for (int q = 0; q < r.count; ++q) nearestInPhiOver(cand, phi1, p0.phi.get(), r.begin[q], r.end[q]);
    } else {
      cand = nearestInPhi<N>(phi1, p0.phi.get(), p0.n);
    }
    s::Vf tx[N], ty[N];
    s::Mask valid[N];
    [[maybe_unused]] s::Vf t1 = s::setF(0.f), tPair[N];
    [[maybe_unused]] LaneTimeFrame frame[N];
    if constexpr (Timed) t1 = s::loadF(p1.t.get() + i, tail, s::setF(0.f));
    for (int k = 0; k < N; ++k) {
      valid[k] = tail & (cand.index[k] > s::setI(-1));
      const s::Vi idx = s::select(valid[k], cand.index[k], s::setI(0));
      const s::Vf x0 = s::gatherF(p0.x.get(), idx), y0 = s::gatherF(p0.y.get(), idx), z0 = s::gatherF(p0.z.get(), idx);
      const s::Vf dz = z1 - z0;
      const s::Vf inv = s::setF(1.f) / s::select(valid[k], dz, s::setF(1.f));
      tx[k] = (x1 - x0) * inv;
      ty[k] = (y1 - y0) * inv;
      if constexpr (Timed) {
        frame[k] = laneTimeFrame(x1, y1, z1, tx[k], ty[k]);
        const s::Vf b0 = frame[k].beamTime(z0, s::gatherF(p0.t.get(), idx)), b1 = frame[k].beamTime(z1, t1);
        valid[k] = valid[k] & (s::absF(b1 - b0) < window);
        tPair[k] = (b0 + b1) * s::setF(0.5f);
      }
    }
    // The best third hit per pair candidate k over the P2 hits [begin, end), in index order, each
    // k its own chain of compares (one chain through every k was bound by the compare's latency);
    // storeBestTriplets merges the k in the scan's order. The lanes a scan does not use start it
    // at a best of -1, which no scatter (a sum of squares) beats, so the scan needs no mask.
    s::Vf best[N];
    s::Vi bestJ[N];
    for (int k = 0; k < N; ++k) bestJ[k] = s::setI(0);
    auto beginScans = [&](const s::Mask (&use)[N]) {
      for (int k = 0; k < N; ++k) best[k] = s::select(use[k], s::setF(1e30f), s::setF(-1.f));
    };
    auto endScans = [&](const s::Mask (&use)[N]) {
      for (int k = 0; k < N; ++k) best[k] = s::select(use[k], best[k], s::setF(1e30f));
    };
    // The hit's index as a vector counted along (a broadcast from a register costs two operations).
    auto scanThirds = [&](int begin, int end) {
      s::Vi jv = s::setI(begin);
      for (int j = begin; j < end; ++j, jv = jv + s::setI(1)) {
        const s::Vf x2 = s::setF(p2.x[j]), y2 = s::setF(p2.y[j]), dz2 = s::setF(p2.z[j]) - z1;
        const s::Vf ex = x1 - x2, ey = y1 - y2;
        [[maybe_unused]] s::Vf t2 = s::setF(0.f), z2 = s::setF(0.f);
        if constexpr (Timed) {
          t2 = s::setF(p2.t[j]);
          z2 = s::setF(p2.z[j]);
        }
        for (int k = 0; k < N; ++k) {
          const s::Vf dx = s::fmadd(tx[k], dz2, ex), dy = s::fmadd(ty[k], dz2, ey);
          const s::Vf scatter = s::fmadd(dx, dx, dy * dy);
          s::Mask better = scatter < best[k];
          if constexpr (Timed) better = better & (s::absF(t2 - frame[k].timeAt(z2, tPair[k])) < window);
          best[k] = s::select(better, scatter, best[k]);
          bestJ[k] = s::select(better, jv, bestJ[k]);
        }
      }
    };
    if (pairsSorted) {
      SeedPairs& pairs = sc.pairs;
      const float reach = std::sqrt(params.maxScatterSeeding);
      // Searched here, as the vector of P1 hits: the pairs whose windows lie within
      // kDirectPairMargin of the vector's P1 phis (the P1 hits are in phi order, and a line
      // through two hits nearest in phi keeps its phi), over the union of their windows; the
      // others (wide windows, lines that turn in phi) are staged and searched by
      // searchSortedPairs among pairs of close windows.
      const bool direct = span1.hi - span1.lo <= kMaxDirectP1Span;
      const s::Vf directLo = s::setF(span1.lo - kDirectPairMargin), directHi = s::setF(span1.hi + kDirectPairMargin);
      s::Mask searchHere[N];
      PhiWindow here[2];
      for (int k = 0; k < N; ++k) {
        const LanePhiWindow w0 = phiWindowOfReach(x1, y1, z1, tx[k], ty[k], p2.zMin[0], p2.zMax[0], reach, p2.rMin[0]);
        const LanePhiWindow w1 = phiWindowOfReach(x1, y1, z1, tx[k], ty[k], p2.zMin[1], p2.zMax[1], reach, p2.rMin[1]);
        // A pair that passes inside both modules' innermost hits can take none (most of the wide
        // windows: lines that head for the beam axis): not searched; in one module, that module
        // not searched (a negative half).
        valid[k] = s::andNot(w0.none & w1.none, valid[k]);
        const s::Vf lo0 = w0.centre - w0.half, hi0 = w0.centre + w0.half, lo1 = w1.centre - w1.half, hi1 = w1.centre + w1.half;
        const s::Mask within0 = w0.none | ((directLo <= lo0) & (hi0 <= directHi));
        const s::Mask within1 = w1.none | ((directLo <= lo1) & (hi1 <= directHi));
        searchHere[k] = direct ? valid[k] & within0 & within1 : s::firstN(0);
        here[0].add(s::andNot(w0.none, searchHere[k]), lo0, hi0);
        here[1].add(s::andNot(w1.none, searchHere[k]), lo1, hi1);
        const s::Mask staged = s::andNot(searchHere[k], valid[k]);
        const s::Vf half0 = s::select(w0.none, s::setF(-1.f), w0.half), half1 = s::select(w1.none, s::setF(-1.f), w1.half);
        const int at = pairs.n;
        s::compressStore(pairs.x1.get() + at, staged, x1);
        s::compressStore(pairs.y1.get() + at, staged, y1);
        s::compressStore(pairs.z1.get() + at, staged, z1);
        s::compressStore(pairs.tx.get() + at, staged, tx[k]);
        s::compressStore(pairs.ty.get() + at, staged, ty[k]);
        s::compressStore(pairs.centre0.get() + at, staged, w0.centre);
        s::compressStore(pairs.half0.get() + at, staged, half0);
        s::compressStore(pairs.centre1.get() + at, staged, w1.centre);
        s::compressStore(pairs.half1.get() + at, staged, half1);
        if constexpr (Timed) {
          s::compressStore(pairs.zBeam.get() + at, staged, frame[k].zBeam);
          s::compressStore(pairs.flightPerZ.get() + at, staged, frame[k].flightPerZ);
          s::compressStore(pairs.tPair.get() + at, staged, tPair[k]);
        }
        const int slot = k * p1.n + i;
        pairs.n += s::compressStore(pairs.slot.get() + at, staged, s::iota() + s::setI(slot));
        s::storeI(pairs.p0.get() + slot, tail, cand.index[k]);
      }
      PhiRanges thirds;
      for (int m = 0; m < 2; ++m)
        if (here[m].lo <= here[m].hi) addPhiRangesWith(thirds, blockedModuleBounds(p2, m, m ? split2 : 0, m ? p2.n : split2), here[m].lo, here[m].hi);
      beginScans(searchHere);
      for (int q = 0; q < thirds.count; ++q) scanThirds(thirds.begin[q], thirds.end[q]);
      endScans(searchHere);
      for (int k = 0; k < N; ++k) {
        const int slot = k * p1.n + i;
        s::storeF(pairs.bestScatter.get() + slot, tail, best[k]);
        s::storeI(pairs.bestJ.get() + slot, tail, bestJ[k]);
      }
      continue;  // the staged ones searched below, and all merged, when every pair is staged
    }
    beginScans(valid);
    scanThirds(0, p2.n);
    endScans(valid);
    storeBestTriplets<N>(best, bestJ, cand.index, tail, maxScatter, sc, i);
  }
  if (pairsSorted) {
    searchSortedPairs<Timed>(p2, params, sc.pairs);
    for (int i = 0; i < p1.n; i += s::kLanes) {
      const s::Mask tail = s::firstN(p1.n - i);
      s::Vf best[N];
      s::Vi bestJ[N], p0Of[N];
      for (int k = 0; k < N; ++k) {
        const std::size_t at = std::size_t(k) * std::size_t(p1.n) + std::size_t(i);
        best[k] = s::loadF(sc.pairs.bestScatter.get() + at, tail, s::setF(1e30f));
        bestJ[k] = s::loadI(sc.pairs.bestJ.get() + at, tail, s::setI(0));
        p0Of[k] = s::loadI(sc.pairs.p0.get() + at, tail, s::setI(-1));
      }
      storeBestTriplets<N>(best, bestJ, p0Of, tail, maxScatter, sc, i);
    }
  }
}

// The accepted seeds of a round become candidates, appended to `out` with the compress-store;
// they take (p1 hit, p2 hit) as their last two hits, and with times the mean of the three.
template <bool Timed>
void emitSeeds(const PlaneHits& p0, const PlaneHits& p1, const PlaneHits& p2, const SeedChoices& sc, TrackingWorkspace& ws,
                      Candidates& out) {
  for (int i = 0; i < p1.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(p1.n - i);
    const s::Mask accept = tail & (s::loadI(sc.accepted.get() + i, tail, s::setI(0)) == s::setI(1));
    if (s::none(accept)) continue;
    const s::Vi j = s::loadI(sc.p2.get() + i, accept, s::setI(0)), i0 = s::loadI(sc.p0.get() + i, accept, s::setI(0));
    const int at = out.n;
    s::compressStore(out.x0.get() + at, accept, s::loadF(p1.x.get() + i, tail, s::setF(0.f)));
    s::compressStore(out.y0.get() + at, accept, s::loadF(p1.y.get() + i, tail, s::setF(0.f)));
    s::compressStore(out.z0.get() + at, accept, s::loadF(p1.z.get() + i, tail, s::setF(0.f)));
    s::compressStore(out.x1.get() + at, accept, s::gatherF(p2.x.get(), j));
    s::compressStore(out.y1.get() + at, accept, s::gatherF(p2.y.get(), j));
    s::compressStore(out.z1.get() + at, accept, s::gatherF(p2.z.get(), j));
    s::compressStore(out.scatter.get() + at, accept, s::loadF(sc.scatter.get() + i, tail, s::setF(0.f)));
    s::compressStore(out.nHits.get() + at, accept, s::setI(3));
    if constexpr (Timed) {
      // The frame of the pair's line, as bestTriplets made it.
      const s::Vf x1 = s::loadF(p1.x.get() + i, tail, s::setF(0.f)), y1 = s::loadF(p1.y.get() + i, tail, s::setF(0.f));
      const s::Vf z1 = s::loadF(p1.z.get() + i, tail, s::setF(0.f));
      const s::Vf z0 = s::gatherF(p0.z.get(), i0), inv = s::setF(1.f) / s::select(accept, z1 - z0, s::setF(1.f));
      const LaneTimeFrame f =
          laneTimeFrame(x1, y1, z1, (x1 - s::gatherF(p0.x.get(), i0)) * inv, (y1 - s::gatherF(p0.y.get(), i0)) * inv);
      const s::Vf t = (f.beamTime(z0, s::gatherF(p0.t.get(), i0)) + f.beamTime(z1, s::loadF(p1.t.get() + i, tail, s::setF(0.f))) +
                       f.beamTime(s::gatherF(p2.z.get(), j), s::gatherF(p2.t.get(), j))) *
                      s::setF(1.f / 3.f);
      s::compressStore(out.t.get() + at, accept, t);
      s::compressStore(out.tHits.get() + at, accept, s::setF(3.f));
      s::compressStore(out.zBeam.get() + at, accept, f.zBeam);
      s::compressStore(out.flightPerZ.get() + at, accept, f.flightPerZ);
    }
    out.n += s::compressStore(out.skipped.get() + at, accept, s::setI(0));
    std::uint32_t bits = s::bits(accept);
    int slot = at;
    while (bits) {
      const int l = __builtin_ctz(bits);
      bits &= bits - 1;
      const int row = ws.pool.add();
      std::int32_t* hits = ws.pool.row(row);
      hits[0] = p0.hit[s::lane(i0, l)];
      hits[1] = p1.hit[i + l];
      hits[2] = p2.hit[s::lane(j, l)];
      out.track[slot++] = row;
    }
  }
}

// Seeding (paper section 2.4) with the seeds taken best first: each round finds the best
// triplet of every free P1 hit, takes them in increasing scatter while their hits are free,
// and compresses the used hits away. While a round takes seeds, another follows (up to
// seedingRounds) among the hits left: a P1 hit whose triplet lost a hit to a better seed tries
// again, and one whose N nearest P0 hits gave no triplet now has other nearest hits (the paper:
// excluding used clusters lets more distant ones be tested, which finds displaced tracks).
template <int N, bool Timed, bool Windowed>
void seedTriplets(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, const TrackingParameters& params, TrackingWorkspace& ws,
                  Candidates& out) {
  for (int round = 0; round < params.seedingRounds; ++round) {
    if (p0.n == 0 || p1.n == 0 || p2.n == 0) return;
    out.reserve(static_cast<std::size_t>(out.n + p1.n));
    ws.seeds.reserve(static_cast<std::size_t>(p1.n));
    bestTriplets<N, Timed, Windowed>(p0, p1, p2, params, ws.seeds);
    acceptSeedsBestFirst(p0, p1, p2, ws.seeds);
    const int before = out.n;
    emitSeeds<Timed>(p0, p1, p2, ws.seeds, ws, out);
    if (out.n == before) return;  // no seed taken: no hit flagged
    removeUsedHits<Timed>(p0);
    removeUsedHits<Timed>(p1);
    removeUsedHits<Timed>(p2);
  }
}

struct BestHit {
  s::Vf scatter;
  s::Vi index;
};

// The hit of [begin, end) closest to each lane's straight-line extrapolation; timed, among the
// hits within the time window of the lane's track time.
template <bool Timed>
void bestHitIn(const PlaneHits& plane, int begin, int end, s::Vf x1, s::Vf y1, s::Vf z1, s::Vf tx, s::Vf ty, const LaneTimeFrame& frame,
               s::Vf time, s::Vf window, BestHit& b) {
  s::Vi jv = s::setI(begin);  // the index counted along (scanThirds in bestTriplets)
  for (int j = begin; j < end; ++j, jv = jv + s::setI(1)) {
    const s::Vf zj = s::setF(plane.z[j]);
    const s::Vf dz = zj - z1;
    const s::Vf dx = s::fmadd(tx, dz, x1 - s::setF(plane.x[j]));
    const s::Vf dy = s::fmadd(ty, dz, y1 - s::setF(plane.y[j]));
    const s::Vf scatter = s::fmadd(dx, dx, dy * dy);
    s::Mask better = scatter < b.scatter;
    if constexpr (Timed) better = better & (s::absF(s::setF(plane.t[j]) - frame.timeAt(zj, time)) < window);
    b.scatter = s::select(better, scatter, b.scatter);
    b.index = s::select(better, jv, b.index);
  }
}

// Extension core: each candidate is extrapolated to every hit of the plane; the least
// scatter under maxScatterExtending extends it, each hit going to one candidate only
// (shareExtensionHits). Candidates that found no hit are kept while they have skipped at most
// maxSkippedPlanes planes; beyond that they are finished (more than three hits, or three under
// maxScatter3Hits) or dropped.
// Windowed (a plane of extension_window_min_hits or more, each module sorted by phi): each vector of
// candidates searches only the hits of its lanes' phi window per module, from the reach of the
// larger of the extension and overlap cuts (widenByReach), so the same hits are chosen. The
// union over a vector's lanes is narrow because the traversal puts the candidates in phi order
// before such a plane (sortCandidatesByPhi); its bounds are counted from the plane's block index
// (BlockedModuleBounds).
template <bool Timed, bool Windowed = false>
void extendCandidates(Candidates& in, PlaneHits& plane, const TrackingParameters& params, TrackingWorkspace& ws, Candidates& next) {
  next.n = 0;
  next.reserve(static_cast<std::size_t>(in.n));
  ws.finished.reserve(static_cast<std::size_t>(ws.finished.n + in.n));
  auto& choice = ws.extension;
  choice.reserve(static_cast<std::size_t>(in.n));
  const s::Vf maxScatter = s::setF(params.maxScatterExtending);
  const s::Vf max3 = s::setF(params.maxScatter3Hits);
  const s::Vi maxSkipped = s::setI(params.maxSkippedPlanes);
  const s::Vf window = s::setF(params.timeWindow);
  // Pass 1: every candidate's closest hit of each module of the plane: the better one extends
  // it, the other is attached too when close (a particle crossing where the halves overlap).
  const int split = firstOfSecondModule(plane);
  [[maybe_unused]] const float reach = std::sqrt(std::max(params.maxScatterExtending, params.overlapHits ? params.maxScatterOverlap : 0.f));
  const bool windowed = Windowed && extendedByWindows(plane, params);
  for (int i = 0; i < in.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(in.n - i);
    const s::Vf x0 = s::loadF(in.x0.get() + i, tail, s::setF(0.f)), y0 = s::loadF(in.y0.get() + i, tail, s::setF(0.f));
    const s::Vf z0 = s::loadF(in.z0.get() + i, tail, s::setF(0.f));
    const s::Vf x1 = s::loadF(in.x1.get() + i, tail, s::setF(0.f)), y1 = s::loadF(in.y1.get() + i, tail, s::setF(0.f));
    const s::Vf z1 = s::loadF(in.z1.get() + i, tail, s::setF(1.f));
    const s::Vf inv = s::setF(1.f) / (z1 - z0);
    const s::Vf tx = (x1 - x0) * inv, ty = (y1 - y0) * inv;
    [[maybe_unused]] s::Vf time = s::setF(0.f);
    LaneTimeFrame frame{s::setF(0.f), s::setF(0.f)};
    if constexpr (Timed) {
      time = s::loadF(in.t.get() + i, tail, s::setF(0.f));
      frame = {s::loadF(in.zBeam.get() + i, tail, s::setF(0.f)), s::loadF(in.flightPerZ.get() + i, tail, s::setF(0.f))};
    }
    BestHit a{s::setF(1e30f), s::setI(0)}, b{s::setF(1e30f), s::setI(0)};
    if (windowed) {
      for (int m = 0; m < 2; ++m) {
        PhiWindow w;
        widenByReach(w, tail, x1, y1, z1, tx, ty, plane.zMin[m], plane.zMax[m], reach, plane.rMin[m]);
        PhiRanges r;
        addPhiRangesWith(r, blockedModuleBounds(plane, m, m ? split : 0, m ? plane.n : split), w.lo, w.hi);
        for (int q = 0; q < r.count; ++q) bestHitIn<Timed>(plane, r.begin[q], r.end[q], x1, y1, z1, tx, ty, frame, time, window, m ? b : a);
      }
    } else {
      bestHitIn<Timed>(plane, 0, split, x1, y1, z1, tx, ty, frame, time, window, a);
      bestHitIn<Timed>(plane, split, plane.n, x1, y1, z1, tx, ty, frame, time, window, b);
    }
    const s::Mask aFirst = a.scatter <= b.scatter;
    const s::Mask found = tail & (s::select(aFirst, a.scatter, b.scatter) < maxScatter);
    s::storeF(choice.best.get() + i, s::select(found, s::select(aFirst, a.scatter, b.scatter), s::setF(kNoHitScatter)));
    s::storeI(choice.bestJ.get() + i, s::select(aFirst, a.index, b.index));
    s::storeF(choice.other.get() + i, s::select(aFirst, b.scatter, a.scatter));
    s::storeI(choice.otherJ.get() + i, s::select(aFirst, b.index, a.index));
  }
  shareExtensionHits(in, plane, params.maxScatterExtending, params.overlapHits ? params.maxScatterOverlap : 0.f, choice,
                     Timed ? params.timeWindow : 0.f);
  // Pass 2: candidates grow by the hits they were given, then are kept, finished or dropped.
  for (int i = 0; i < in.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(in.n - i);
    s::Vf x0 = s::loadF(in.x0.get() + i, tail, s::setF(0.f)), y0 = s::loadF(in.y0.get() + i, tail, s::setF(0.f));
    s::Vf z0 = s::loadF(in.z0.get() + i, tail, s::setF(0.f));
    s::Vf x1 = s::loadF(in.x1.get() + i, tail, s::setF(0.f)), y1 = s::loadF(in.y1.get() + i, tail, s::setF(0.f));
    s::Vf z1 = s::loadF(in.z1.get() + i, tail, s::setF(1.f));
    s::Vf scatterSum = s::loadF(in.scatter.get() + i, tail, s::setF(0.f));
    s::Vi nHits = s::loadI(in.nHits.get() + i, tail, s::setI(0));
    s::Vi skipped = s::loadI(in.skipped.get() + i, tail, s::setI(0));
    [[maybe_unused]] s::Vf time = s::setF(0.f), tHits = s::setF(0.f);
    [[maybe_unused]] LaneTimeFrame frame{s::setF(0.f), s::setF(0.f)};
    if constexpr (Timed) {
      time = s::loadF(in.t.get() + i, tail, s::setF(0.f));
      tHits = s::loadF(in.tHits.get() + i, tail, s::setF(1.f));
      frame = {s::loadF(in.zBeam.get() + i, tail, s::setF(0.f)), s::loadF(in.flightPerZ.get() + i, tail, s::setF(0.f))};
    }
    const s::Vi track = s::loadI(in.track.get() + i, tail, s::setI(0));
    const s::Vf best = s::loadF(choice.best.get() + i, tail, s::setF(kNoHitScatter));
    const s::Vi bestJ = s::loadI(choice.bestJ.get() + i, tail, s::setI(0));
    const s::Mask found = tail & (best < maxScatter);
    const s::Mask overlap = params.overlapHits ? found & (s::loadF(choice.other.get() + i, tail, s::setF(kNoHitScatter)) <
                                                         s::setF(params.maxScatterOverlap))
                                               : s::firstN(0);
    if (s::any(found)) {
      std::uint32_t bits = s::bits(found);
      const std::uint32_t overlapBits = s::bits(overlap);
      while (bits) {
        const int l = __builtin_ctz(bits);
        bits &= bits - 1;
        const int row = s::lane(track, l), n = s::lane(nHits, l);
        appendHit(ws.pool, row, n, plane.hit[s::lane(bestJ, l)]);
        if (overlapBits >> l & 1) appendHit(ws.pool, row, n + 1, plane.hit[choice.otherJ[i + l]]);
      }
      x0 = s::select(found, x1, x0);
      y0 = s::select(found, y1, y0);
      z0 = s::select(found, z1, z0);
      const s::Vi at = s::select(found, bestJ, s::setI(0));
      x1 = s::select(found, s::gatherF(plane.x.get(), at), x1);
      y1 = s::select(found, s::gatherF(plane.y.get(), at), y1);
      z1 = s::select(found, s::gatherF(plane.z.get(), at), z1);
      scatterSum = s::select(found, scatterSum + best, scatterSum);
      if constexpr (Timed) {
        const s::Vf tHit = frame.beamTime(s::gatherF(plane.z.get(), at), s::gatherF(plane.t.get(), at)), grown = tHits + s::setF(1.f);
        time = s::select(found, time + (tHit - time) / grown, time);
        tHits = s::select(found, grown, tHits);
      }
      nHits = s::select(found, nHits + s::setI(1), nHits);
      nHits = s::select(overlap, nHits + s::setI(1), nHits);
    }
    skipped = s::select(found, s::setI(0), skipped + s::setI(1));
    const s::Mask keep = tail & !(skipped > maxSkipped);
    const s::Mask done = andNot(keep, tail) & ((nHits > s::setI(3)) | (scatterSum < max3));
    const int at = next.n;
    s::compressStore(next.x0.get() + at, keep, x0);
    s::compressStore(next.y0.get() + at, keep, y0);
    s::compressStore(next.z0.get() + at, keep, z0);
    s::compressStore(next.x1.get() + at, keep, x1);
    s::compressStore(next.y1.get() + at, keep, y1);
    s::compressStore(next.z1.get() + at, keep, z1);
    s::compressStore(next.scatter.get() + at, keep, scatterSum);
    if constexpr (Timed) {
      s::compressStore(next.t.get() + at, keep, time);
      s::compressStore(next.tHits.get() + at, keep, tHits);
      s::compressStore(next.zBeam.get() + at, keep, frame.zBeam);
      s::compressStore(next.flightPerZ.get() + at, keep, frame.flightPerZ);
    }
    s::compressStore(next.nHits.get() + at, keep, nHits);
    s::compressStore(next.skipped.get() + at, keep, skipped);
    next.n += s::compressStore(next.track.get() + at, keep, track);
    auto& fin = ws.finished;
    s::compressStore(fin.track.get() + fin.n, done, track);
    s::compressStore(fin.scatter.get() + fin.n, done, scatterSum);
    fin.n += s::compressStore(fin.nHits.get() + fin.n, done, nHits);
  }
  removeUsedHits<Timed>(plane);
}

// The candidates in the order of the phi where their lines reach zNext, the next plane's z (mm),
// into `out` (a counting sort into kCandidatePhiBins bins, stable within each): for the windowed
// extension, whose windows are the union over a vector's lanes, centred where the lanes' lines
// cross the plane. By the phi of the last hit instead (which a track from the beam line keeps),
// the candidates that do not come from it (most are random combinations at K = 8 overlays)
// spread a fifth of the vectors over more than 3 rad, and those scanned 70% of the hits.
inline constexpr int kCandidatePhiBins = 256;
template <bool Timed>
void sortCandidatesByPhi(const Candidates& in, float zNext, Candidates& out, TrackingWorkspace& ws) {
  constexpr float kPi = 3.14159265f;
  const std::size_t n = static_cast<std::size_t>(in.n);
  ws.candidatePhi.resize(n + s::kLanes);
  ws.candidateBin.resize(n);
  for (int i = 0; i < in.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(in.n - i);
    const s::Vf x0 = s::loadF(in.x0.get() + i, tail, s::setF(0.f)), y0 = s::loadF(in.y0.get() + i, tail, s::setF(0.f));
    const s::Vf z0 = s::loadF(in.z0.get() + i, tail, s::setF(0.f));
    const s::Vf x1 = s::loadF(in.x1.get() + i, tail, s::setF(1.f)), y1 = s::loadF(in.y1.get() + i, tail, s::setF(0.f));
    const s::Vf z1 = s::loadF(in.z1.get() + i, tail, s::setF(1.f));
    const s::Vf along = (s::setF(zNext) - z1) / (z1 - z0);
    s::storeF(ws.candidatePhi.data() + i, tail, fastAtan2(s::fmadd(y1 - y0, along, y1), s::fmadd(x1 - x0, along, x1)));
  }
  ws.binStart.assign(kCandidatePhiBins + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const float f = (ws.candidatePhi[i] + kPi) * (kCandidatePhiBins / (2 * kPi));
    const int bin = static_cast<int>(std::clamp(f, 0.f, float(kCandidatePhiBins - 1)));
    ws.candidateBin[i] = bin;
    ++ws.binStart[bin + 1];
  }
  for (int b = 0; b < kCandidatePhiBins; ++b) ws.binStart[b + 1] += ws.binStart[b];
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(ws.binStart[ws.candidateBin[i]]++);
    out.x0[k] = in.x0[i];
    out.y0[k] = in.y0[i];
    out.z0[k] = in.z0[i];
    out.x1[k] = in.x1[i];
    out.y1[k] = in.y1[i];
    out.z1[k] = in.z1[i];
    out.scatter[k] = in.scatter[i];
    out.nHits[k] = in.nHits[i];
    out.skipped[k] = in.skipped[i];
    out.track[k] = in.track[i];
    if constexpr (Timed) {
      out.t[k] = in.t[i];
      out.tHits[k] = in.tHits[i];
      out.zBeam[k] = in.zBeam[i];
      out.flightPerZ[k] = in.flightPerZ[i];
    }
  }
  out.n = in.n;
}

// Candidates left when the traversal ends are finished by the same rule.
inline void finishCandidates(Candidates& in, const TrackingParameters& params, TrackingWorkspace& ws) {
  auto& fin = ws.finished;
  fin.reserve(static_cast<std::size_t>(fin.n + in.n));
  for (int i = 0; i < in.n; i += s::kLanes) {
    const s::Mask tail = s::firstN(in.n - i);
    const s::Vi nHits = s::loadI(in.nHits.get() + i, tail, s::setI(0));
    const s::Vf scatterSum = s::loadF(in.scatter.get() + i, tail, s::setF(1e30f));
    const s::Mask done = tail & ((nHits > s::setI(3)) | (scatterSum < s::setF(params.maxScatter3Hits)));
    s::compressStore(fin.track.get() + fin.n, done, s::loadI(in.track.get() + i, tail, s::setI(0)));
    s::compressStore(fin.scatter.get() + fin.n, done, scatterSum);
    fin.n += s::compressStore(fin.nHits.get() + fin.n, done, nHits);
  }
  in.n = 0;
}

template <int N, bool Timed, bool Windowed>
void findTracksWith(const EventHits& hits, const TrackingParameters& params, TrackingWorkspace& ws, TrackList& out) {
  ws.pool.rows = 0;
  ws.finished.n = 0;
  ws.planesLoadedByPhi = 0;
  auto load = [&](int plane, PlaneHits& p) {
    // A plane not worth the sort is loaded as it is: every windowed path asks for p.byPhi.
    if (Windowed && loadedByPhi<Timed>(hits, plane, params)) {
      loadPlaneByPhi(hits, plane, p, ws.planeOrder, ws.phiSort);
      ++ws.planesLoadedByPhi;
    } else {
      loadPlane(hits, plane, p);
    }
  };
  load(kNumPlanes - 1, ws.planes[0]);
  PlaneHits* p0 = &ws.planes[0];
  PlaneHits* p1 = &ws.planes[1];
  PlaneHits* p2 = &ws.planes[2];
  Candidates* cur = &ws.candidates[0];
  Candidates* nxt = &ws.candidates[1];
  cur->n = 0;
  // Traversal order: the last plane (largest z) first.
  load(kNumPlanes - 2, *p1);
  for (int plane = kNumPlanes - 3; plane >= 0; --plane) {
    load(plane, *p2);
    extendCandidates<Timed, Windowed>(*cur, *p2, params, ws, *nxt);
    std::swap(cur, nxt);
    const std::uint64_t t1 = __rdtsc();
    seedTriplets<N, Timed, Windowed>(*p0, *p1, *p2, params, ws, *cur);
    ws.seedingTicks += __rdtsc() - t1;
    // The next plane extended with windows: the candidates in phi order for narrow ones.
    if (Windowed && plane > 0 && cur->n > 4 * s::kLanes && extendedByWindows<Timed>(hits, plane - 1, params)) {
      sortCandidatesByPhi<Timed>(*cur, hits.z[hits.planePrefix[plane - 1]], *nxt, ws);
      std::swap(cur, nxt);
    }
    // Pointer rotation: the plane that leaves the window is refilled next.
    PlaneHits* freed = p0;
    p0 = p1;
    p1 = p2;
    p2 = freed;
  }
  finishCandidates(*cur, params, ws);
  collectFinishedTracks(ws, out);
}

inline void findTracks(int candidates, const EventHits& hits, const TrackingParameters& params, TrackingWorkspace& ws,
                       TrackList& out) {
  // Times are used where the hits have them and the window is on (reco/TrackTime.h).
  const bool timed = usesTimes(hits, params), windowed = params.search == Search::Window;
  withCandidateCount(candidates, [&](auto N) {
    constexpr int n = decltype(N)::value;
    if (timed && windowed) findTracksWith<n, true, true>(hits, params, ws, out);
    else if (timed) findTracksWith<n, true, false>(hits, params, ws, out);
    else if (windowed) findTracksWith<n, false, true>(hits, params, ws, out);
    else findTracksWith<n, false, false>(hits, params, ws, out);
  });
}

inline void seedCore(int candidates, PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, const TrackingParameters& params,
                     TrackingWorkspace& ws, Candidates& out) {
  withCandidateCount(candidates, [&](auto N) {
    if (params.search == Search::Window) seedTriplets<decltype(N)::value, false, true>(p0, p1, p2, params, ws, out);
    else seedTriplets<decltype(N)::value, false, false>(p0, p1, p2, params, ws, out);
  });
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
