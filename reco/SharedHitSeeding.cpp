#include "reco/SharedHitSeeding.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "events/Geometry.h"
#include "kernels/PaddedArray.h"
#include "reco/TrackTime.h"

namespace velobench {

namespace {

// The hits of `f` plane by plane sorted by x into `out`; each plane's z range and innermost radius
// are f's (the same hits).
void sortByX(const SelectedHits& f, SharedHitSeedWorkspace& ws) {
  SelectedHits& out = ws.byX;
  const std::size_t n = static_cast<std::size_t>(f.planeStart[kNumPlanes]);
  for (auto* v : {&out.x, &out.y, &out.z}) v->resize(n);
  out.hit.resize(n);
  out.planeStart = f.planeStart;
  out.zMin = f.zMin, out.zMax = f.zMax, out.rMin = f.rMin;
  ws.order.resize(n);
  std::iota(ws.order.begin(), ws.order.end(), 0);
  for (int p = 0; p < kNumPlanes; ++p) {
    const auto begin = ws.order.begin() + f.planeStart[p], end = ws.order.begin() + f.planeStart[p + 1];
    std::sort(begin, end, [&](std::int32_t a, std::int32_t b) { return f.x[a] < f.x[b]; });
    for (auto k = f.planeStart[p]; k < f.planeStart[p + 1]; ++k) {
      const std::int32_t i = ws.order[k];
      out.x[k] = f.x[i];
      out.y[k] = f.y[i];
      out.z[k] = f.z[i];
      out.hit[k] = f.hit[i];
    }
    auto& start = ws.binStart[p];
    const std::int32_t first = f.planeStart[p], n = f.planeStart[p + 1] - first;
    std::int32_t k = 0;
    for (int bin = 0; bin <= SharedHitSeedWorkspace::kXBins; ++bin) {
      while (k < n && SharedHitSeedWorkspace::xBinOf(out.x[first + k]) < bin) ++k;
      start[bin] = k;
    }
  }
}

// [first, last) of the plane's sorted hits in the bins that [lo, hi] touches: every hit within
// [lo, hi], and some beside it.
std::pair<std::int32_t, std::int32_t> xRange(const SharedHitSeedWorkspace& ws, int plane, float lo, float hi) {
  const auto& start = ws.binStart[plane];
  return {start[SharedHitSeedWorkspace::xBinOf(lo)], start[SharedHitSeedWorkspace::xBinOf(hi) + 1]};
}

}  // namespace

int seedFromTrackFirstHits(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free, SharedHitSeedWorkspace& ws,
                           TrackList& tracks) {
  if (!params.sharedHitSeeds) return 0;
  // The first hit of every track, by plane (a counting sort).
  ws.firstStart.fill(0);
  ws.firstHit.resize(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    std::int32_t first = tracks.hits[tracks.offset[t]];
    for (auto k = tracks.offset[t]; k < tracks.offset[t + 1]; ++k)
      if (hits.z[tracks.hits[k]] < hits.z[first]) first = tracks.hits[k];
    ws.firstHit[t] = first;
    ++ws.firstStart[planeOfModule(hits.module[first]) + 1];
  }
  for (int p = 0; p < kNumPlanes; ++p) ws.firstStart[p + 1] += ws.firstStart[p];
  ws.firstByPlane.resize(tracks.size());
  {
    auto next = ws.firstStart;
    for (std::int32_t h : ws.firstHit) ws.firstByPlane[next[planeOfModule(hits.module[h])]++] = h;
  }
  auto& available = free.available;
  // May hold hits taken since: the take below checks them. The window search sorts each plane's
  // by x and searches only the x ranges the cuts allow: the same triplets (ties are broken by the
  // hits, not their order), fewer tested.
  // Under 64 free hits per plane on average the sort costs more than the scans it shortens
  // (measured against --search all: K = 2 overlays, about 40, 22% slower with it; README).
  const bool windowed = params.search == Search::Window && free.byPlane.planeStart[kNumPlanes] >= kSharedHitWindowMinFree * kNumPlanes;
  ws.windowed = windowed;
  if (windowed) sortByX(free.byPlane, ws);
  const SelectedHits& f = windowed ? ws.byX : free.byPlane;
  ws.triplets.clear();
  const float maxSlope = params.sharedHitSeedMaxSlope, cut = params.maxScatterSharedHitSeed, reachX = std::sqrt(cut);
  const bool timed = usesTimes(hits, params);
  // From the shared hit c (plane p-2) and a free hit b (p-1) out to the free hits a of plane p:
  // there are fewer first hits than free ones. Both searches are the backend's
  // (kernels/SharedHitPairs-inl.h): few hits pass either.
  ws.passingB.resize(hits.size() + kSlack);
  ws.passingA.resize(hits.size() + kSlack);
  ws.passingScatter.resize(hits.size() + kSlack);
  for (int plane = 2; plane < kNumPlanes; ++plane) {
    const std::int32_t aBegin = f.planeStart[plane], na = f.planeStart[plane + 1] - aBegin;
    const std::int32_t bBegin = f.planeStart[plane - 1], nb = f.planeStart[plane] - bBegin;
    if (na == 0 || nb == 0) continue;
    const float *ax = f.x.data() + aBegin, *ay = f.y.data() + aBegin, *az = f.z.data() + aBegin;
    const float *bx = f.x.data() + bBegin, *by = f.y.data() + bBegin, *bz = f.z.data() + bBegin;
    for (std::int32_t ic = ws.firstStart[plane - 2]; ic < ws.firstStart[plane - 1]; ++ic) {
      const std::int32_t c = ws.firstByPlane[ic];
      const float cx = hits.x[c], cy = hits.y[c], cz = hits.z[c];
      const float reach = sharedHitPairReach(params);
      std::int32_t jBegin = 0, jEnd = nb;
      if (windowed) {  // |cx - bx| <= reach |cz - bz| <= reach times the farthest z of plane p-1 (1 um of slack for rounding)
        const float r = reach * std::max(std::abs(cz - f.zMin[plane - 1]), std::abs(cz - f.zMax[plane - 1])) + 1e-3f;
        std::tie(jBegin, jEnd) = xRange(ws, plane - 1, cx - r, cx + r);
      }
      const int passing = kernels.hitsWithinSlope(bx + jBegin, by + jBegin, bz + jBegin, jEnd - jBegin, cx, cy, cz, reach, ws.passingB.data());
      for (int q = 0; q < passing; ++q) {
        const std::int32_t j = jBegin + ws.passingB[q];
        std::int32_t iBegin = 0, iEnd = na;
        if (windowed) {
          // The x part of the cut, (vx da - ux dc)^2 < cut da^2 with v = c - b, u = a - b, puts
          // ax within bx + da (vx +- sqrt(cut)) / dc: linear in da = az - bz, so over the z range
          // of plane p its ends are at the range's ends (2 um of slack for rounding).
          const float dc = cz - bz[j], vx = cx - bx[j];
          const float inv = 1.f / dc, lo = (f.zMin[plane] - bz[j]) * inv, hi = (f.zMax[plane] - bz[j]) * inv;
          const float e0 = lo * (vx - reachX), e1 = lo * (vx + reachX), e2 = hi * (vx - reachX), e3 = hi * (vx + reachX);
          std::tie(iBegin, iEnd) = xRange(ws, plane, bx[j] + std::min(std::min(e0, e1), std::min(e2, e3)) - 2e-3f,
                                          bx[j] + std::max(std::max(e0, e1), std::max(e2, e3)) + 2e-3f);
        }
        const int near = kernels.linesPassingNear(ax + iBegin, ay + iBegin, az + iBegin, iEnd - iBegin, bx[j], by[j], bz[j], cx, cy, cz,
                                                  maxSlope, cut, ws.passingA.data(), ws.passingScatter.data());
        for (int q2 = 0; q2 < near; ++q2) {
          const std::int32_t i = iBegin + ws.passingA[q2];
          const std::int32_t triplet[3] = {f.hit[aBegin + i], f.hit[bBegin + j], c};
          if (timed && !timesAgree(hits, triplet, params.timeWindow)) continue;
          ws.triplets.push_back({ws.passingScatter[q2], {triplet[0], triplet[1], triplet[2]}});
        }
      }
    }
  }
  sortBestFirst(ws.triplets);
  int added = 0;
  for (const auto& t : ws.triplets) {
    if (!available[t.hits[0]] || !available[t.hits[1]]) continue;
    available[t.hits[0]] = available[t.hits[1]] = 0;
    tracks.hits.insert(tracks.hits.end(), t.hits, t.hits + 3);
    tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
    tracks.scatter.push_back(t.scatter);
    ++added;
  }
  return added;
}

}  // namespace velobench
