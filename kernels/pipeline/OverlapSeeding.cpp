#include "kernels/pipeline/OverlapSeeding.h"

#include <algorithm>
#include <cmath>

namespace velobench {

namespace {

// First hit of the plane's second module in [begin, end) (hits stay ordered by module).
std::int32_t secondModuleStart(const EventHits& hits, std::int32_t begin, std::int32_t end) {
  std::int32_t k = begin;
  while (k < end && hits.module[k] == hits.module[begin]) ++k;
  return k;
}

}  // namespace

int seedOverlapPairs(const BackendImpl& impl, const EventHits& hits, const TrackingParameters& params, OverlapSeedWorkspace& ws,
                     TrackList& tracks) {
  if (!params.overlapSeeds) return 0;
  ws.available.assign(hits.size(), 1);
  for (std::int32_t h : tracks.hits) ws.available[h] = 0;
  ws.triplets.clear();
  const float window = params.overlapSeedWindow;
  for (int plane = 0; plane < kNumPlanes; ++plane) {
    const auto begin = static_cast<std::int32_t>(hits.planePrefix[plane]), end = static_cast<std::int32_t>(hits.planePrefix[plane + 1]);
    const std::int32_t second = secondModuleStart(hits, begin, end);
    ws.freeSecond.clear();
    for (std::int32_t b = second; b < end; ++b)
      if (ws.available[b]) ws.freeSecond.push_back(b);
    if (ws.freeSecond.empty()) continue;
    for (std::int32_t a = begin; a < second; ++a) {
      if (!ws.available[a]) continue;
      for (const std::int32_t b : ws.freeSecond) {
        if (std::abs(hits.x[b] - hits.x[a]) > window || std::abs(hits.y[b] - hits.y[a]) > window) continue;
        const float dz = hits.z[b] - hits.z[a];
        if (std::abs(dz) < 1.f) continue;  // the two modules of a plane are 12.5 mm apart
        const std::int32_t down = dz > 0 ? b : a, up = dz > 0 ? a : b;  // larger z, smaller z
        const float tx = (hits.x[b] - hits.x[a]) / dz, ty = (hits.y[b] - hits.y[a]) / dz;
        // The third hit in the next plane on either side, from the pair's nearer hit.
        for (const int step : {+1, -1}) {
          const int other = plane + step;
          if (other < 0 || other >= kNumPlanes) continue;
          const std::int32_t from = step > 0 ? down : up;
          const auto ob = static_cast<std::int32_t>(hits.planePrefix[other]);
          const int n = static_cast<int>(hits.planePrefix[other + 1]) - ob;
          const int j = impl.closestHit(hits.x.data() + ob, hits.y.data() + ob, hits.z.data() + ob, ws.available.data() + ob, n,
                                        {hits.x[from], hits.y[from], hits.z[from]}, tx, ty, params.maxScatterOverlapSeed);
          if (j < 0) continue;
          const std::int32_t c = ob + j;
          const float ex = hits.x[from] + tx * (hits.z[c] - hits.z[from]) - hits.x[c];
          const float ey = hits.y[from] + ty * (hits.z[c] - hits.z[from]) - hits.y[c];
          const float scatter = ex * ex + ey * ey;
          ws.triplets.push_back(step > 0 ? OverlapSeedWorkspace::Triplet{scatter, {c, down, up}}
                                         : OverlapSeedWorkspace::Triplet{scatter, {down, up, c}});
        }
      }
    }
  }
  // Best first; ties by hit indices, so every backend makes the same choice (std::sort, unlike
  // std::stable_sort, needs no buffer).
  std::sort(ws.triplets.begin(), ws.triplets.end(), [](const auto& l, const auto& r) {
    if (l.scatter != r.scatter) return l.scatter < r.scatter;
    return std::lexicographical_compare(l.hits, l.hits + 3, r.hits, r.hits + 3);
  });
  int added = 0;
  for (const auto& t : ws.triplets) {
    if (!ws.available[t.hits[0]] || !ws.available[t.hits[1]] || !ws.available[t.hits[2]]) continue;
    for (std::int32_t h : t.hits) {
      ws.available[h] = 0;
      tracks.hits.push_back(h);
    }
    tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
    tracks.scatter.push_back(t.scatter);
    ++added;
  }
  return added;
}

}  // namespace velobench
