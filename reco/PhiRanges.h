#pragma once
// The window search's index ranges over a plane whose modules are each sorted by phi
// (loadPlaneByPhi), from the bounds of a module: scalar binary searches here (the sharing of
// extension hits), counted with vectors in every backend's seeding and extension
// (BlockedModuleBounds, reco/Tracking-inl.h).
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
// The bounds of a module [from, to) of the plane's phis by binary searches over the module (the
// tracking's vector code counts them from an index of blocks instead: BlockedModuleBounds).
struct WholeModuleBounds {
  const float* phi;
  int from, to;
  int lower(float v) const { return from + static_cast<int>(firstNotBelow(phi + from, to - from, v)); }
  int upper(float v) const { return from + static_cast<int>(firstAbove(phi + from, to - from, v)); }
};
template <class Bounds>
inline void addPhiRangesWith(PhiRanges& r, const Bounds& m, float lo, float hi) {
  constexpr float kPi = 3.14159265f, kTwoPi = 6.28318531f;
  if (!(hi - lo < kTwoPi)) {
    r.add(m.from, m.to);
  } else if (lo < -kPi) {
    r.add(m.from, m.upper(hi));
    r.add(m.lower(lo + kTwoPi), m.to);
  } else if (hi > kPi) {
    r.add(m.from, m.upper(hi - kTwoPi));
    r.add(m.lower(lo), m.to);
  } else {
    r.add(m.lower(lo), m.upper(hi));
  }
}
inline void addPhiRanges(PhiRanges& r, const PlaneHits& p, int from, int to, float lo, float hi) {
  addPhiRangesWith(r, WholeModuleBounds{p.phi.get(), from, to}, lo, hi);
}
// Index ranges of the hits [m.from, m.to) (one module, sorted by phi) that hold the n nearest in phi
// (circular) to every phi in [lo, hi]: those within n places of where [lo, hi] falls, around the
// circle, so a nearest-in-phi search over them finds what the module's whole scan finds. In
// index order, as the whole scan meets them.
template <class Bounds>
inline void addNearestRangesWith(PhiRanges& r, const Bounds& m, float lo, float hi, int n) {
  const int from = m.from, to = m.to;
  int b = m.lower(lo) - n;
  int e = m.upper(hi) + n;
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
