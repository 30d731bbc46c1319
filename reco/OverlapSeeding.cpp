#include "reco/OverlapSeeding.h"

#include <cmath>
#include <utility>

#include "kernels/PaddedArray.h"
#include "reco/TrackTime.h"

namespace velobench {

int seedOverlapPairs(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free,
                     OverlapSeedWorkspace& ws, TrackList& tracks) {
  if (!params.overlapSeeds) return 0;
  ws.triplets.clear();
  auto& available = free.available;
  const auto& f = free.byPlane;
  const float window = params.overlapSeedWindow;
  const bool timed = usesTimes(hits, params);
  const float reach = std::sqrt(params.maxScatterOverlapSeed);
  ws.inWindow.resize(f.x.size() + kSlack);
  for (int plane = 0; plane < kNumPlanes; ++plane) {
    const std::int32_t begin = f.planeStart[plane], end = f.planeStart[plane + 1];
    // The pairs: a hit a of the plane's first module (2 plane) with a hit b of its second. In hit
    // order the first module's hits come first and b is any of the rest; in x order (--search
    // window) b is one of the other module within a's x window.
    std::int32_t second = begin;
    if (!f.byX)
      while (second < end && hits.module[f.hit[second]] == hits.module[f.hit[begin]]) ++second;
    const int firstModule = f.byX ? 2 * plane : begin < end ? hits.module[f.hit[begin]] : 0;
    for (std::int32_t ia = begin; ia < (f.byX ? end : second); ++ia) {
      if (f.byX && hits.module[f.hit[ia]] != firstModule) continue;
      const auto [bBegin, bEnd] = f.byX ? f.xRange(plane, f.x[ia] - window, f.x[ia] + window) : std::pair{second, end};
      // The window first, in lanes: at K = 8 overlays 0.4 of the x range's 29.5 hits pass it and
      // lie in the other module.
      const int inWindow =
          kernels.hitsInBox(f.x.data() + bBegin, f.y.data() + bBegin, bEnd - bBegin, f.x[ia], f.y[ia], window, ws.inWindow.data());
      for (int q = 0; q < inWindow; ++q) {
        const std::int32_t ib = bBegin + ws.inWindow[q];
        if (f.byX && hits.module[f.hit[ib]] == firstModule) continue;
        const float dz = f.z[ib] - f.z[ia];
        if (std::abs(dz) < 1.f) continue;  // the two modules of a plane are 12.5 mm apart
        const std::int32_t a = f.hit[ia], b = f.hit[ib];
        const std::int32_t down = dz > 0 ? b : a, up = dz > 0 ? a : b;  // larger z, smaller z
        const float tx = (f.x[ib] - f.x[ia]) / dz, ty = (f.y[ib] - f.y[ia]) / dz;
        // With times: the pair's beam times agree, and the third hit's with their mean.
        TimeGate gate{};
        if (timed) {
          const std::int32_t pair[2] = {a, b};
          const TrackTime tt = trackTimeOf(hits, a, b, pair, 2);
          if (!(std::abs(tt.beamTime(hits.z[a], hits.t[a]) - tt.beamTime(hits.z[b], hits.t[b])) < params.timeWindow)) continue;
          gate = {nullptr, tt.t, tt.zBeam, tt.flightPerZ, params.timeWindow};
        }
        // The third hit in the next plane on either side, from the pair's nearer hit.
        for (const int step : {+1, -1}) {
          const int other = plane + step;
          if (other < 0 || other >= kNumPlanes) continue;
          const std::int32_t from = step > 0 ? down : up;
          if (!f.mayReach(other, hits.x[from], hits.y[from], hits.z[from], tx, ty, reach)) continue;
          const auto [ob, oEnd] = f.xRangeOfLine(other, hits.x[from], hits.z[from], tx, reach);
          gate.t = timed ? f.t.data() + ob : nullptr;
          const int j = kernels.closestHit(f.x.data() + ob, f.y.data() + ob, f.z.data() + ob, f.available.data() + ob, oEnd - ob,
                                        hits.x[from], hits.y[from], hits.z[from], tx, ty, params.maxScatterOverlapSeed,
                                        timed ? &gate : nullptr);
          if (j < 0) continue;
          const std::int32_t c = f.hit[ob + j];
          const float ex = hits.x[from] + tx * (hits.z[c] - hits.z[from]) - hits.x[c];
          const float ey = hits.y[from] + ty * (hits.z[c] - hits.z[from]) - hits.y[c];
          const float scatter = ex * ex + ey * ey;
          ws.triplets.push_back(step > 0 ? ScoredTriplet{scatter, {c, down, up}} : ScoredTriplet{scatter, {down, up, c}});
        }
      }
    }
  }
  sortBestFirst(ws.triplets);
  int added = 0;
  for (const auto& t : ws.triplets) {
    if (!available[t.hits[0]] || !available[t.hits[1]] || !available[t.hits[2]]) continue;
    for (std::int32_t h : t.hits) {
      available[h] = 0;
      tracks.hits.push_back(h);
    }
    tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
    tracks.scatter.push_back(t.scatter);
    ++added;
  }
  return added;
}

}  // namespace velobench
