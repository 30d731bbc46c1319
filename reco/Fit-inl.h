// The track fit (reco/Fit.h) per backend, compiled in the generated reco/backends/<name>.cpp
// with the tracking. Lanes are tracks, as in mkFit's Matriplex: a group of kLanes tracks has its
// hits copied lane by lane into a [hit][lane] block, in order and reversed, so that each filter
// step is whole vectors, a lane that has run out of hits keeping its state by a select. Per lane
// it is the same sequence of operations as one filter per track; on the backends with FMA the
// compiler fuses the products into the sums, so the states differ from the scalar and SSE
// backends' in the last bits.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernels/simd/TargetRegion.h"
#include "kernels/simd/Wrappers.h"

#ifndef VELOBENCH_TARGET_NS
#error "select the backend first: include kernels/simd/ForTarget.h"
#endif
#include "reco/EventHits.h"
#include "reco/Fit.h"
#include "reco/Tracking.h"

#if defined(VELOBENCH_FIT_INL_H_) != defined(VELOBENCH_TARGET_TOGGLE)
#ifdef VELOBENCH_FIT_INL_H_
#undef VELOBENCH_FIT_INL_H_
#else
#define VELOBENCH_FIT_INL_H_
#endif

VELOBENCH_BEGIN_TARGET(VELOBENCH_TARGET)
namespace velobench::VELOBENCH_TARGET_NS {
namespace s = ::velobench::simd::VELOBENCH_TARGET;
namespace fit {

// Both projections at once: their covariances start equal and see the same steps, so they stay
// equal and are propagated once (the same operations as one filter per projection).
struct Filter2D {
  s::Vf x, y, tx, ty, pxx, pxt, ptt, z;
  void predict(s::Vf zNext) {
    const s::Vf dz = zNext - z;
    x = x + tx * dz;
    y = y + ty * dz;
    pxx = pxx + (s::setF(2.f) * dz * pxt + dz * dz * ptt);
    pxt = pxt + dz * ptt;
    ptt = ptt + s::setF(kFitScatteringPerMm) * s::absF(dz);
    z = zNext;
  }
  void update(s::Vf mx, s::Vf my) {
    const s::Vf sum = pxx + s::setF(kFitMeasurementVariance);
    const s::Vf kx = pxx / sum, kt = pxt / sum;
    const s::Vf rx = mx - x, ry = my - y;
    x = x + kx * rx;
    tx = tx + kt * rx;
    y = y + kx * ry;
    ty = ty + kt * ry;
    // pxx - kx pxx and pxt - kt pxx written as kx v and kt v: the same values without the
    // cancellation of nearly equal terms (kx is close to 1 after a long step: 1 - 4e-5 for the
    // second hit of a track 25 mm on, where the subtraction kept 3 digits).
    ptt = ptt - kt * pxt;
    pxt = kt * s::setF(kFitMeasurementVariance);
    pxx = kx * s::setF(kFitMeasurementVariance);
  }
  void keepWhere(s::Mask stay, const Filter2D& before) {
    x = s::select(stay, before.x, x);
    y = s::select(stay, before.y, y);
    tx = s::select(stay, before.tx, tx);
    ty = s::select(stay, before.ty, ty);
    pxx = s::select(stay, before.pxx, pxx);
    pxt = s::select(stay, before.pxt, pxt);
    ptt = s::select(stay, before.ptt, ptt);
    z = s::select(stay, before.z, z);
  }
};

// From hits 0 and 1 of the block (their lanes' first two).
inline Filter2D startAt(const float* x, const float* y, const float* z) {
  const s::Vf x0 = s::loadF(x), y0 = s::loadF(y), z0 = s::loadF(z);
  const s::Vf dz = s::loadF(z + s::kLanes) - z0;
  return {x0, y0, (s::loadF(x + s::kLanes) - x0) / dz, (s::loadF(y + s::kLanes) - y0) / dz,
          s::setF(kFitMeasurementVariance), s::setF(0.f), s::setF(1e-2f), z0};
}

struct LaneStates {
  s::Vf x, y, z, tx, ty;
};
inline LaneStates extrapolate(const Filter2D& f, s::Vf z) {
  const s::Vf dz = z - f.z;
  return {f.x + f.tx * dz, f.y + f.ty * dz, z, f.tx, f.ty};
}

inline void storeState(FitWorkspace::LaneBlock& out, int slot, const LaneStates& st, const Filter2D& f) {
  float* const row = out.values.data() + std::size_t(slot) * FitWorkspace::kValuesPerState * s::kLanes;
  const s::Vf v[FitWorkspace::kValuesPerState] = {st.x, st.y, st.z, st.tx, st.ty, f.pxx, f.ptt};
  for (int k = 0; k < FitWorkspace::kValuesPerState; ++k) s::storeF(row + k * s::kLanes, v[k]);
}

inline TrackState stateOf(const FitWorkspace::LaneBlock& block, int slot, int lane) {
  const float* const row = block.values.data() + std::size_t(slot) * FitWorkspace::kValuesPerState * s::kLanes + lane;
  auto at = [&](int k) { return row[k * s::kLanes]; };
  return {at(0), at(1), at(2), at(3), at(4), at(5), at(5), at(6), at(6)};
}
}  // namespace fit

inline void fitTracks(const EventHits& h, const TrackList& tracks, FitWorkspace& ws, std::vector<FittedTrack>& out) {
  constexpr int L = s::kLanes;
  const int nTracks = static_cast<int>(tracks.size());
  out.resize(tracks.size());
  auto& block = ws.block;
  // Each lane's track on its own (the same states in any grouping): grouped by length, a stable
  // counting sort.
  auto lengthOf = [&](int t) { return static_cast<std::int32_t>(tracks.offset[t + 1] - tracks.offset[t]); };
  auto binOf = [&](int t) { return std::min<int>(lengthOf(t), FitWorkspace::kLengthBins - 1); };
  auto& order = ws.byLength;
  order.resize(tracks.size());
  std::array<int, FitWorkspace::kLengthBins + 1> start{};
  for (int t = 0; t < nTracks; ++t) ++start[binOf(t) + 1];
  for (int b = 0; b < FitWorkspace::kLengthBins; ++b) start[b + 1] += start[b];
  for (int t = 0; t < nTracks; ++t) order[start[binOf(t)]++] = t;
  for (int first = 0; first < nTracks; first += L) {
    const int lanes = std::min(L, nTracks - first);
    alignas(64) std::int32_t length[L] = {};
    alignas(64) std::int32_t backward[L] = {};
    int longest = 2;
    for (int l = 0; l < lanes; ++l) {
      length[l] = lengthOf(order[first + l]);
      longest = std::max(longest, int(length[l]));
    }
    block.ensure(longest, L);
    // The block: hit k of lane l at [k * L + l], in traversal order (up) and reversed (down).
    // Past a lane's last hit its last hit is repeated (finite values; the selects drop them); a
    // track of fewer than 2 hits is not fitted, its lane given a line of two hits.
    for (int l = 0; l < L; ++l) {
      const int n = length[l];
      const std::int32_t* hits = l < lanes ? tracks.hits.data() + tracks.offset[order[first + l]] : nullptr;
      for (int k = 0; k < longest; ++k) {
        float ux = 0.f, uy = 0.f, uz = float(k), dx = 0.f, dy = 0.f, dz = float(k);
        if (n >= 2) {
          const std::int32_t i = hits[std::min(k, n - 1)], j = hits[std::max(n - 1 - k, 0)];
          ux = h.x[i], uy = h.y[i], uz = h.z[i], dx = h.x[j], dy = h.y[j], dz = h.z[j];
        }
        const std::size_t at = std::size_t(k) * L + l;
        block.upX[at] = ux, block.upY[at] = uy, block.upZ[at] = uz;
        block.downX[at] = dx, block.downY[at] = dy, block.downZ[at] = dz;
      }
      // Hits are in traversal order (decreasing z). The end nearer the beam line is the origin
      // (compared as squared radii: the same order, without hypot's careful scaling).
      const auto radius2 = [&](std::int32_t k) { return h.x[k] * h.x[k] + h.y[k] * h.y[k]; };
      if (n >= 2) backward[l] = radius2(hits[0]) < radius2(hits[n - 1]);
    }
    const s::Vi len = s::loadI(length);
    fit::Filter2D up = fit::startAt(block.upX.data(), block.upY.data(), block.upZ.data());
    fit::Filter2D down = fit::startAt(block.downX.data(), block.downY.data(), block.downZ.data());
    // Towards the larger index in both orders; the two chains of divisions are independent.
    for (int k = 1; k < longest; ++k) {
      const s::Mask done = !(len > s::setI(k));
      const std::size_t at = std::size_t(k) * L;
      const fit::Filter2D upBefore = up, downBefore = down;
      up.predict(s::loadF(block.upZ.data() + at));
      down.predict(s::loadF(block.downZ.data() + at));
      up.update(s::loadF(block.upX.data() + at), s::loadF(block.upY.data() + at));
      down.update(s::loadF(block.downX.data() + at), s::loadF(block.downY.data() + at));
      up.keepWhere(done, upBefore);
      down.keepWhere(done, downBefore);
    }
    // Towards the beam: forward tracks in traversal order, backward ones in reverse.
    const s::Mask isBackward = s::loadI(backward) == s::setI(1);
    fit::Filter2D nearBeam = up, farEnd = down;
    nearBeam.keepWhere(isBackward, down);
    farEnd.keepWhere(isBackward, up);
    const s::Vf t2 = nearBeam.tx * nearBeam.tx + nearBeam.ty * nearBeam.ty;
    const s::Vf toBeam = nearBeam.z - (nearBeam.x * nearBeam.tx + nearBeam.y * nearBeam.ty) / t2;
    const s::Vf zBeam = s::select(t2 > s::setF(0.f), toBeam, nearBeam.z);
    fit::storeState(block, 0, fit::extrapolate(nearBeam, zBeam), nearBeam);
    fit::storeState(block, 1, fit::extrapolate(farEnd, s::select(isBackward, s::setF(kUpstreamEndVeloZ), s::setF(kEndVeloZ))), farEnd);
    // chi2 of the beam state's line at z = 0, over the hits in traversal order.
    const fit::LaneStates atZero = fit::extrapolate(nearBeam, s::setF(0.f));
    s::Vf chi2 = s::setF(0.f);
    for (int k = 0; k < longest; ++k) {
      const std::size_t at = std::size_t(k) * L;
      const s::Vf z = s::loadF(block.upZ.data() + at);
      const s::Vf dx = atZero.x + z * atZero.tx - s::loadF(block.upX.data() + at);
      const s::Vf dy = atZero.y + z * atZero.ty - s::loadF(block.upY.data() + at);
      chi2 = s::select(len > s::setI(k), chi2 + (dx * dx + dy * dy), chi2);
    }
    alignas(64) float chi2s[L];
    s::storeF(chi2s, chi2);
    for (int l = 0; l < lanes; ++l) {
      FittedTrack& f = out[std::size_t(order[first + l])];
      if (length[l] < 2) {
        f = {};
        continue;
      }
      f = {fit::stateOf(block, 0, l), fit::stateOf(block, 1, l), chi2s[l], backward[l] != 0};
    }
  }
}

}  // namespace velobench::VELOBENCH_TARGET_NS
VELOBENCH_END_TARGET()

#endif  // per-target guard
