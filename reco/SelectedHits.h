#pragma once
// A subset of an event's hits, compacted by plane in hit order, for the closest-hit searches after
// the tracking (end extension, overlap and shared-hit seeds): they scan the hits they may take,
// not whole planes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "reco/EventHits.h"
#include "reco/Tracking.h"

namespace velobench {

struct SelectedHits {
  std::vector<float> x, y, z;
  std::vector<float> t;                 // ns, only when the hits have times
  std::vector<std::int32_t> hit;        // index into EventHits
  std::vector<std::int32_t> available;  // 1 until taken (KernelSet::closestHit's flags)
  std::array<std::int32_t, kNumPlanes + 1> planeStart{};
  // Per plane, of the hits kept: the z range and the least distance from the beam axis (mm).
  std::array<float, kNumPlanes> zMin{}, zMax{}, rMin{};

  // Whether a hit of the plane can lie within `reach` (mm) of the straight line through
  // (x, y, z) with slopes (tx, ty): not where the circle that holds the line's points over the
  // plane's z range, widened by the reach, lies inside the plane's innermost hit (a hit at radius
  // rho is at least rho - |m| from the circle's middle m; 1 um of slack for rounding). Most of
  // the end extension's searches towards the beam are refused here: the line passes the beam axis
  // closer than any hit.
  bool mayReach(int plane, float x, float y, float z, float tx, float ty, float reach) const {
    if (planeStart[plane] == planeStart[plane + 1]) return false;
    const float dz = 0.5f * (zMin[plane] + zMax[plane]) - z;
    const float xm = x + tx * dz, ym = y + ty * dz;
    const float radius = std::sqrt(tx * tx + ty * ty) * 0.5f * (zMax[plane] - zMin[plane]) + reach + 1e-3f;
    return std::sqrt(xm * xm + ym * ym) + radius >= rMin[plane];
  }

  // Keeps the hits h with keep(h), every one available.
  template <typename Keep>
  void select(const EventHits& hits, Keep keep) {
    for (auto* v : {&x, &y, &z}) v->resize(hits.size());
    t.resize(hits.hasTimes() ? hits.size() : 0);
    hit.resize(hits.size());
    // Every hit is written and the count moves by the keep flag: no branch on it.
    std::int32_t n = 0;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      planeStart[plane] = n;
      for (auto h = hits.planePrefix[plane]; h < hits.planePrefix[plane + 1]; ++h) {
        x[n] = hits.x[h];
        y[n] = hits.y[h];
        z[n] = hits.z[h];
        hit[n] = static_cast<std::int32_t>(h);
        n += keep(static_cast<std::int32_t>(h)) ? 1 : 0;
      }
    }
    planeStart[kNumPlanes] = n;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      float lo = 1e30f, hi = -1e30f, r2 = 1e30f;
      for (auto k = planeStart[plane]; k < planeStart[plane + 1]; ++k) {
        lo = std::min(lo, z[k]);
        hi = std::max(hi, z[k]);
        r2 = std::min(r2, x[k] * x[k] + y[k] * y[k]);
      }
      zMin[plane] = lo, zMax[plane] = hi, rMin[plane] = std::sqrt(r2);
    }
    if (!t.empty())
      for (std::int32_t k = 0; k < n; ++k) t[k] = hits.t[hit[k]];
    available.assign(static_cast<std::size_t>(n), 1);
  }
};

// The hits on no track, collected once for the seeding steps that follow the tracking (overlap
// seeds, then shared-hit seeds): each clears `available` for the hits it takes, so a later step
// sees them taken, while `byPlane` keeps the hits as collected.
struct FreeHits {
  std::vector<std::int32_t> available;  // per EventHits index: 1 while on no track
  SelectedHits byPlane;

  void collect(const EventHits& hits, const TrackList& tracks) {
    available.assign(hits.size(), 1);
    for (std::int32_t h : tracks.hits) available[h] = 0;
    byPlane.select(hits, [&](std::int32_t h) { return available[h] != 0; });
  }
};

// A 3-hit track proposed by those seeding steps: hits in traversal order (decreasing z).
struct ScoredTriplet {
  float scatter;
  std::int32_t hits[3];
};

// Best first; ties by hit indices, so every backend makes the same choice (std::sort, unlike
// std::stable_sort, needs no buffer).
inline void sortBestFirst(std::vector<ScoredTriplet>& triplets) {
  std::sort(triplets.begin(), triplets.end(), [](const ScoredTriplet& l, const ScoredTriplet& r) {
    if (l.scatter != r.scatter) return l.scatter < r.scatter;
    return std::lexicographical_compare(l.hits, l.hits + 3, r.hits, r.hits + 3);
  });
}

}  // namespace velobench
