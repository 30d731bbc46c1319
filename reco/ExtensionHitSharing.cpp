#include "reco/ExtensionHitSharing.h"

#include <algorithm>
#include <cmath>

#include "events/FlightTime.h"

namespace velobench {

void shareExtensionHits(const Candidates& in, PlaneHits& plane, float maxScatter, float maxScatterOverlap, ExtensionChoices& c,
                        float timeWindow) {
  // Each hit goes to the closest of the candidates whose closest hit it is; plane.used holds
  // that candidate + 1 until the step ends (removeUsedHits only asks for non-zero).
  c.order.clear();  // the candidates that lost their hit
  // The candidates with a hit first, compacted without a branch (about half have one, so a branch
  // on it is mispredicted as often as not).
  int withHit = 0;
  for (int i = 0; i < in.n; ++i) {
    c.withHit[withHit] = i;
    withHit += c.best[i] < maxScatter;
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
  for (const std::int32_t i : c.order) {
    const float tx = (in.x1[i] - in.x0[i]) / (in.z1[i] - in.z0[i]), ty = (in.y1[i] - in.y0[i]) / (in.z1[i] - in.z0[i]);
    float best = maxScatter;
    std::int32_t bestJ = -1;
    const TrackTime time{in.zBeam[i], in.flightPerZ[i], in.t[i]};
    for (int j = 0; j < plane.n; ++j) {
      if (plane.used[j]) continue;
      if (timeWindow > 0 && !(std::abs(time.beamTime(plane.z[j], plane.t[j]) - time.t) < timeWindow)) continue;
      const float dz = plane.z[j] - in.z1[i];
      const float dx = tx * dz + (in.x1[i] - plane.x[j]), dy = ty * dz + (in.y1[i] - plane.y[j]);
      const float scatter = dx * dx + dy * dy;
      if (scatter < best) {
        best = scatter;
        bestJ = j;
      }
    }
    c.other[i] = kNoHitScatter;  // its overlap hit went with the choice it lost
    c.best[i] = bestJ < 0 ? kNoHitScatter : best;
    if (bestJ < 0) continue;
    c.bestJ[i] = bestJ;
    plane.used[bestJ] = i + 1;
  }
  // Overlap hits, in candidate order, where still free (few candidates have one: one branch on
  // both tests).
  for (int i = 0; i < in.n; ++i) {
    if (!(int(c.best[i] < maxScatter) & int(c.other[i] < maxScatterOverlap))) continue;
    if (plane.used[c.otherJ[i]]) {
      c.other[i] = kNoHitScatter;
      continue;
    }
    plane.used[c.otherJ[i]] = i + 1;
  }
}

}  // namespace velobench
