#include "reco/SharedHitSeeding.h"

#include <cmath>

#include "events/Geometry.h"
#include "reco/TrackTime.h"

namespace velobench {

int seedFromTrackFirstHits(const EventHits& hits, const TrackingParameters& params, FreeHits& free, SharedHitSeedWorkspace& ws,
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
  const auto& f = free.byPlane;  // may hold hits taken since: the take below checks them
  ws.triplets.clear();
  const float maxSlope = params.sharedHitSeedMaxSlope, cut = params.maxScatterSharedHitSeed;
  const bool timed = usesTimes(hits, params);
  // From the shared hit c (plane p-2) and a free hit b (p-1) out to the free hits a of plane p:
  // there are fewer first hits than free ones. With the offsets u = a - b, v = c - b in (x, y)
  // and da, dc in z, c's offset from the line ab is (v da - u dc) / da: tested before dividing.
  // The tests run in loops the compiler vectorises, over flags; few pass either.
  ws.flags.resize(hits.size());
  std::int32_t* const flag = ws.flags.data();
  for (int plane = 2; plane < kNumPlanes; ++plane) {
    const std::int32_t aBegin = f.planeStart[plane], na = f.planeStart[plane + 1] - aBegin;
    const std::int32_t bBegin = f.planeStart[plane - 1], nb = f.planeStart[plane] - bBegin;
    if (na == 0 || nb == 0) continue;
    const float *ax = f.x.data() + aBegin, *ay = f.y.data() + aBegin, *az = f.z.data() + aBegin;
    const float *bx = f.x.data() + bBegin, *by = f.y.data() + bBegin, *bz = f.z.data() + bBegin;
    for (std::int32_t ic = ws.firstStart[plane - 2]; ic < ws.firstStart[plane - 1]; ++ic) {
      const std::int32_t c = ws.firstByPlane[ic];
      const float cx = hits.x[c], cy = hits.y[c], cz = hits.z[c];
      // The pair's slope is within the cut's reach (under 0.1 mm over 25 mm) of the slope c-b.
      const float reach = maxSlope + 0.005f;
      for (std::int32_t j = 0; j < nb; ++j) {
        const float r = reach * std::abs(cz - bz[j]);
        flag[j] = static_cast<int>(std::abs(cx - bx[j]) <= r) & static_cast<int>(std::abs(cy - by[j]) <= r);  // no branch
      }
      for (std::int32_t j = 0; j < nb; ++j) {
        if (!flag[j]) continue;
        const float dc = cz - bz[j], vx = cx - bx[j], vy = cy - by[j];
        // The x part of the cut first: almost no pair has a hit of plane p within it.
        std::int32_t near = 0;
        for (std::int32_t i = 0; i < na; ++i) {
          const float da = az[i] - bz[j], ex = vx * da - (ax[i] - bx[j]) * dc;
          near |= ex * ex < cut * da * da;
        }
        if (!near) continue;
        for (std::int32_t i = 0; i < na; ++i) {
          const float da = az[i] - bz[j], ux = ax[i] - bx[j], uy = ay[i] - by[j];
          const float ex = vx * da - ux * dc, ey = vy * da - uy * dc;
          const float r = maxSlope * std::abs(da);
          if (ex * ex + ey * ey >= cut * da * da || std::abs(ux) > r || std::abs(uy) > r) continue;
          const std::int32_t triplet[3] = {f.hit[aBegin + i], f.hit[bBegin + j], c};
          if (timed && !timesAgree(hits, triplet, params.timeWindow)) continue;
          ws.triplets.push_back({(ex * ex + ey * ey) / (da * da), {triplet[0], triplet[1], triplet[2]}});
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
