#include "kernels/Containers.h"

#include <algorithm>

#include "kernels/pipeline/EventHits.h"
#include "kernels/pipeline/Tracking.h"

namespace velobench {

template <typename T>
void PaddedArray<T>::reserve(std::size_t n) {
  if (data.size() < n + kSlack) data.resize(n + kSlack);
}
template struct PaddedArray<float>;
template struct PaddedArray<std::int32_t>;

void PlaneHits::reserve(std::size_t cap) {
  x.reserve(cap);
  y.reserve(cap);
  z.reserve(cap);
  phi.reserve(cap);
  hit.reserve(cap);
  module.reserve(cap);
  if (used.data.size() < cap + kSlack) used.data.resize(cap + kSlack, 0);
}

void Candidates::reserve(std::size_t cap) {
  for (auto* a : {&x0, &y0, &z0, &x1, &y1, &z1, &scatter}) a->reserve(cap);
  for (auto* a : {&nHits, &skipped, &track}) a->reserve(cap);
}

void SeedChoices::reserve(std::size_t cap) {
  scatter.reserve(cap);
  p0.reserve(cap);
  p2.reserve(cap);
  accepted.reserve(cap);
  if (order.capacity() < cap) order.reserve(cap);
}

void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& c) {
  c.order.clear();
  for (int i = 0; i < p1.n; ++i) {
    c.accepted[i] = 0;
    if (c.scatter[i] < kNoSeedScatter) c.order.push_back(i);
  }
  std::sort(c.order.begin(), c.order.end(), [&](std::int32_t a, std::int32_t b) {
    return c.scatter[a] != c.scatter[b] ? c.scatter[a] < c.scatter[b] : a < b;
  });
  for (const std::int32_t i : c.order) {
    const std::int32_t a = c.p0[i], b = c.p2[i];
    if (p0.used[a] || p2.used[b]) continue;
    p0.used[a] = p2.used[b] = p1.used[i] = 1;
    c.accepted[i] = 1;
  }
}

void ExtensionChoices::reserve(std::size_t cap) {
  best.reserve(cap);
  other.reserve(cap);
  bestJ.reserve(cap);
  otherJ.reserve(cap);
  order.reserve(cap);
}

void shareExtensionHits(const Candidates& in, PlaneHits& plane, float maxScatter, float maxScatterOverlap, ExtensionChoices& c) {
  // Each hit goes to the closest of the candidates whose closest hit it is; plane.used holds
  // that candidate + 1 until the step ends (removeUsedHits only asks for non-zero).
  c.order.clear();  // the candidates that lost their hit
  for (int i = 0; i < in.n; ++i) {
    if (!(c.best[i] < maxScatter)) continue;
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
    for (int j = 0; j < plane.n; ++j) {
      if (plane.used[j]) continue;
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
  // Overlap hits, in candidate order, where still free.
  for (int i = 0; i < in.n; ++i) {
    if (!(c.best[i] < maxScatter) || !(c.other[i] < maxScatterOverlap)) continue;
    if (plane.used[c.otherJ[i]]) {
      c.other[i] = kNoHitScatter;
      continue;
    }
    plane.used[c.otherJ[i]] = i + 1;
  }
}

void TrackPool::grow() { hits.resize(std::max<std::size_t>(1024, 2 * hits.size()) + std::size_t(kMaxTrackHits)); }

void FinishedTracks::reserve(std::size_t cap) {
  track.reserve(cap);
  nHits.reserve(cap);
  scatter.reserve(cap);
}

bool isInstantiatedCandidateCount(int n) {
  for (int k : kCandidateCounts)
    if (k == n) return true;
  return false;
}

void collectFinishedTracks(TrackingWorkspace& ws, TrackList& out) {
  out.clear();
  const auto& fin = ws.finished;
  for (int t = 0; t < fin.n; ++t) {
    const std::int32_t* row = ws.pool.row(fin.track[t]);
    const int n = fin.nHits[t] < kMaxTrackHits ? fin.nHits[t] : kMaxTrackHits;
    out.hits.insert(out.hits.end(), row, row + n);
    out.offset.push_back(static_cast<std::uint32_t>(out.hits.size()));
    out.scatter.push_back(fin.scatter[t]);
  }
}

void loadPlane(const EventHits& h, int plane, PlaneHits& p) {
  const int begin = static_cast<int>(h.planePrefix[plane]), n = static_cast<int>(h.planePrefix[plane + 1]) - begin;
  p.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    p.x[i] = h.x[begin + i];
    p.y[i] = h.y[begin + i];
    p.z[i] = h.z[begin + i];
    p.phi[i] = h.phi[begin + i];
    p.hit[i] = begin + i;
    p.module[i] = h.module[begin + i];
  }
  p.n = n;
}

void reservePhi(EventHits& hits) { hits.phi.resize(hits.size() + kSlack); }
void trimPhi(EventHits& hits) { hits.phi.resize(hits.size()); }

}  // namespace velobench
