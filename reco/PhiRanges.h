#pragma once
// The window search's index ranges over a plane whose modules are each sorted by phi
// (loadPlaneByPhi): scalar, shared by every backend's seeding and extension and by the sharing of
// extension hits.
#include <algorithm>

#include "kernels/SortedBounds.h"
#include "reco/TrackingContainers.h"

namespace velobench {

// Index of the first hit of the plane's second module (hits stay ordered by module).
inline int firstOfSecondModule(const PlaneHits& p) {
  if (p.n == 0) return 0;
  const int first = p.module[0];
  int lo = 0, hi = p.n;
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (p.module[mid] == first) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// Index ranges [begin, end) of a plane holding the phis in [lo, hi] among the hits [from, to)
// (one module, sorted by phi), appended to r: two where the window crosses +-pi, the whole
// module where it is 2 pi wide (or not a number).
struct PhiRanges {
  int begin[6] = {}, end[6] = {};  // two modules, at most three ranges each
  int count = 0;
  void add(int b, int e) {
    if (b >= e) return;
    begin[count] = b;
    end[count] = e;
    ++count;
  }
};
inline void addPhiRanges(PhiRanges& r, const PlaneHits& p, int from, int to, float lo, float hi) {
  constexpr float kPi = 3.14159265f, kTwoPi = 6.28318531f;
  const float* phi = p.phi.get();
  auto lower = [&](float v) { return from + static_cast<int>(firstNotBelow(phi + from, to - from, v)); };
  auto upper = [&](float v) { return from + static_cast<int>(firstAbove(phi + from, to - from, v)); };
  if (!(hi - lo < kTwoPi)) {
    r.add(from, to);
  } else if (lo < -kPi) {
    r.add(from, upper(hi));
    r.add(lower(lo + kTwoPi), to);
  } else if (hi > kPi) {
    r.add(from, upper(hi - kTwoPi));
    r.add(lower(lo), to);
  } else {
    r.add(lower(lo), upper(hi));
  }
}

// Index ranges of the hits [from, to) (one module, sorted by phi) that hold the n nearest in phi
// (circular) to every phi in [lo, hi]: those within n places of where [lo, hi] falls, around the
// circle, so a nearest-in-phi search over them finds what the module's whole scan finds. In
// index order, as the whole scan meets them.
inline void addNearestRanges(PhiRanges& r, const PlaneHits& p, int from, int to, float lo, float hi, int n) {
  const float* phi = p.phi.get();
  int b = from + static_cast<int>(firstNotBelow(phi + from, to - from, lo)) - n;
  int e = from + static_cast<int>(firstAbove(phi + from, to - from, hi)) + n;
  if (!(lo <= hi) || e - b >= to - from) {
    r.add(from, to);
    return;
  }
  const int tail = b < from ? from - b : 0, head = e > to ? e - to : 0;  // the parts around the circle
  b = std::max(b, from);
  e = std::min(e, to);
  r.add(from, from + head);
  r.add(b, e);
  r.add(to - tail, to);
}

}  // namespace velobench
