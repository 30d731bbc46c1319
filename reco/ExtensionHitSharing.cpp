#include "reco/ExtensionHitSharing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "events/FlightTime.h"
#include "reco/PhiRanges.h"

namespace velobench {

namespace {
// The phis [lo, hi] a hit within `reach` (mm) of the line through (x, y, z) with slopes (tx, ty)
// can have at a z in [zMin, zMax]: the angle under which the circle holding the line's segment
// there and the reach is seen from the beam axis, around the segment's middle, with a margin for
// the hits' fast atan2 (as the backends' phiWindowOfReach, in scalar). [-10, 10] where the beam
// axis is within reach; false where the circle lies inside the module's innermost hit (rMin).
bool phiWindowOfLine(float x, float y, float z, float tx, float ty, float zMin, float zMax, float reach, float rMin, float& lo, float& hi) {
  const float dz = 0.5f * (zMin + zMax) - z;
  const float xm = x + tx * dz, ym = y + ty * dz;
  const float radius = std::sqrt(tx * tx + ty * ty) * 0.5f * (zMax - zMin) + reach * 1.001f + 1e-4f;
  const float r2 = xm * xm + ym * ym;
  const float inner = rMin - 1e-3f - radius;
  if (inner > 0.f && r2 < inner * inner) return false;
  if (!(r2 > radius * radius)) {
    lo = -10.f, hi = 10.f;
    return true;
  }
  const float centre = std::atan2(ym, xm), half = std::atan2(radius, std::sqrt(r2 - radius * radius)) + 1e-3f;
  lo = centre - half, hi = centre + half;
  return true;
}
}  // namespace

void shareExtensionHits(const Candidates& in, PlaneHits& plane, float maxScatter, float maxScatterOverlap, ExtensionChoices& c,
                        float timeWindow) {
  // Each hit goes to the closest of the candidates whose closest hit it is; plane.used holds
  // that candidate + 1 until the step ends (removeUsedHits only asks for non-zero).
  c.order.clear();  // the candidates that lost their hit
  // The candidates with a hit first, compacted without a branch (about half have one, so a branch
  // on it is mispredicted as often as not), and those with an overlap hit too, for the end.
  int withHit = 0, withOverlap = 0;
  for (int i = 0; i < in.n; ++i) {
    const bool hit = c.best[i] < maxScatter;
    c.withHit[withHit] = i;
    c.withOverlap[withOverlap] = i;
    withHit += hit;
    withOverlap += hit & (c.other[i] < maxScatterOverlap);
  }
  for (int k = 0; k < withHit; ++k) {
    const int i = c.withHit[k];
    std::int32_t& owner = plane.used[c.bestJ[i]];
    if (owner == 0) {
      owner = i + 1;
    } else if (c.best[i] < c.best[owner - 1]) {
      c.order.push_back(owner - 1);
      owner = i + 1;
    } else {
      c.order.push_back(i);
    }
  }
  // The others, closest first, take the closest hit still free under the cut, or none: two
  // particles close together would otherwise share the nearer one's hit and leave the other's.
  std::sort(c.order.begin(), c.order.end(), [&](std::int32_t a, std::int32_t b) {
    return c.best[a] != c.best[b] ? c.best[a] < c.best[b] : a < b;
  });
  const int split = firstOfSecondModule(plane);
  const float reach = std::sqrt(maxScatter);
  for (const std::int32_t i : c.order) {
    const float tx = (in.x1[i] - in.x0[i]) / (in.z1[i] - in.z0[i]), ty = (in.y1[i] - in.y0[i]) / (in.z1[i] - in.z0[i]);
    float best = maxScatter;
    std::int32_t bestJ = -1;
    const TrackTime time{in.zBeam[i], in.flightPerZ[i], in.t[i]};
    // The plane's hits in index order, or on a plane sorted by phi those of each module's phi
    // window of the cut's reach (the same hits in the same order, less the ones out of reach).
    PhiRanges r;
    if (plane.byPhi) {
      for (int m = 0; m < 2; ++m) {
        float lo, hi;
        if (phiWindowOfLine(in.x1[i], in.y1[i], in.z1[i], tx, ty, plane.zMin[m], plane.zMax[m], reach, plane.rMin[m], lo, hi))
          addPhiRanges(r, plane, m ? split : 0, m ? plane.n : split, lo, hi);
      }
    } else {
      r.add(0, plane.n);
    }
    for (int q = 0; q < r.count; ++q) {
      for (int j = r.begin[q]; j < r.end[q]; ++j) {
        // A taken (or out-of-time) hit scores no scatter instead of skipping the hit on a branch.
        const bool excluded = plane.used[j] != 0 || (timeWindow > 0 && !(std::abs(time.beamTime(plane.z[j], plane.t[j]) - time.t) < timeWindow));
        const float dz = plane.z[j] - in.z1[i];
        const float dx = tx * dz + (in.x1[i] - plane.x[j]), dy = ty * dz + (in.y1[i] - plane.y[j]);
        const float scatter = excluded ? std::numeric_limits<float>::infinity() : dx * dx + dy * dy;
        if (scatter < best) {
          best = scatter;
          bestJ = j;
        }
      }
    }
    c.other[i] = kNoHitScatter;  // its overlap hit went with the choice it lost
    c.best[i] = bestJ < 0 ? kNoHitScatter : best;
    if (bestJ < 0) continue;
    c.bestJ[i] = bestJ;
    plane.used[bestJ] = i + 1;
  }
  // Overlap hits, in candidate order, where still free. Only the candidates listed at the start
  // can have one (one that lost its hit above lost its overlap hit with it: tested again).
  for (int k = 0; k < withOverlap; ++k) {
    const int i = c.withOverlap[k];
    if (!(int(c.best[i] < maxScatter) & int(c.other[i] < maxScatterOverlap))) continue;
    if (plane.used[c.otherJ[i]]) {
      c.other[i] = kNoHitScatter;
      continue;
    }
    plane.used[c.otherJ[i]] = i + 1;
  }
}

}  // namespace velobench
