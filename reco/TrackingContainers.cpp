#include "reco/TrackingContainers.h"

#include <algorithm>

#include "reco/EventHits.h"
#include "reco/Tracking.h"

namespace velobench {

void PlaneHits::reserve(std::size_t cap) {
  x.reserve(cap);
  y.reserve(cap);
  z.reserve(cap);
  phi.reserve(cap);
  t.reserve(cap);
  hit.reserve(cap);
  module.reserve(cap);
  if (used.data.size() < cap + kSlack) used.data.resize(cap + kSlack, 0);
}

void Candidates::reserve(std::size_t cap) {
  for (auto* a : {&x0, &y0, &z0, &x1, &y1, &z1, &scatter, &t, &tHits, &zBeam, &flightPerZ}) a->reserve(cap);
  for (auto* a : {&nHits, &skipped, &track}) a->reserve(cap);
}

void SeedChoices::reserve(std::size_t cap) {
  scatter.reserve(cap);
  p0.reserve(cap);
  p2.reserve(cap);
  accepted.reserve(cap);
  if (order.capacity() < cap) order.reserve(cap);
}

void ExtensionChoices::reserve(std::size_t cap) {
  best.reserve(cap);
  other.reserve(cap);
  bestJ.reserve(cap);
  otherJ.reserve(cap);
  order.reserve(cap);
}

void TrackPool::grow() { hits.resize(std::max<std::size_t>(1024, 2 * hits.size()) + std::size_t(kMaxTrackHits)); }

void FinishedTracks::reserve(std::size_t cap) {
  track.reserve(cap);
  nHits.reserve(cap);
  scatter.reserve(cap);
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
  if (h.hasTimes())
    for (int i = 0; i < n; ++i) p.t[i] = h.t[begin + i];
  p.n = n;
}

void reservePhi(EventHits& hits) { hits.phi.resize(hits.size() + kSlack); }
void trimPhi(EventHits& hits) { hits.phi.resize(hits.size()); }

}  // namespace velobench
