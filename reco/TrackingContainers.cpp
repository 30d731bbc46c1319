#include "reco/TrackingContainers.h"

#include <algorithm>
#include <numeric>

#include "reco/EventHits.h"
#include "reco/PhiRanges.h"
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

void SeedPairs::reserve(std::size_t pairs) {
  for (auto* a : {&x1, &y1, &z1, &tx, &ty, &zBeam, &flightPerZ, &tPair, &centre0, &half0, &centre1, &half1, &bestScatter}) a->reserve(pairs);
  for (auto* a : {&slot, &order, &bestJ, &p0}) a->reserve(pairs);
  if (key.size() < pairs) key.resize(pairs);
}

void ExtensionChoices::reserve(std::size_t cap) {
  best.reserve(cap);
  other.reserve(cap);
  bestJ.reserve(cap);
  otherJ.reserve(cap);
  order.reserve(cap);
  if (withHit.size() < cap) {
    withHit.resize(cap);
    withOverlap.resize(cap);
  }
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
  // Column by column: in one loop the columns might overlap, for all the compiler knows, and it
  // copied them a value at a time.
  std::copy_n(h.x.data() + begin, n, p.x.get());
  std::copy_n(h.y.data() + begin, n, p.y.get());
  std::copy_n(h.z.data() + begin, n, p.z.get());
  std::copy_n(h.phi.data() + begin, n, p.phi.get());
  std::copy_n(h.module.data() + begin, n, p.module.get());
  std::iota(p.hit.get(), p.hit.get() + n, begin);
  if (h.hasTimes()) std::copy_n(h.t.data() + begin, n, p.t.get());
  p.n = n;
  p.byPhi = false;
  p.blocksFor = -1;
}

void setZRange(PlaneHits& p) {
  int split = 0;
  while (split < p.n && p.module[split] == p.module[0]) ++split;
  for (int m = 0; m < 2; ++m) {
    const int begin = m ? split : 0, end = m ? p.n : split;
    // In locals: the members may alias the columns, so updating them stored and reloaded each
    // one per hit (2 ns a hit at K = 8 overlays).
    float zMin = begin < end ? p.z[begin] : 0.f, zMax = zMin, r2 = 1e30f;
    for (int i = begin; i < end; ++i) {
      zMin = std::min(zMin, p.z[i]);
      zMax = std::max(zMax, p.z[i]);
      r2 = std::min(r2, p.x[i] * p.x[i] + p.y[i] * p.y[i]);
    }
    p.zMin[m] = zMin;
    p.zMax[m] = zMax;
    p.rMin[m] = begin < end ? std::sqrt(r2) : 0.f;
  }
}

void sortByPhi(const float* phi, std::int32_t firstHit, std::size_t n, PhiKey* out, PhiSortBuffers& b) {
  if (n < 2) {
    if (n == 1) out[0] = {phi[0], firstHit};
    return;
  }
  // The range of the keys that are numbers, in eight running minima and maxima: one waits on the
  // compare's latency at every key.
  float lo[8], hi[8];
  for (int l = 0; l < 8; ++l) lo[l] = 1e30f, hi[l] = -1e30f;
  std::size_t i8 = 0;
  for (; i8 + 8 <= n; i8 += 8)
    for (int l = 0; l < 8; ++l) {
      lo[l] = phi[i8 + l] < lo[l] ? phi[i8 + l] : lo[l];
      hi[l] = phi[i8 + l] > hi[l] ? phi[i8 + l] : hi[l];
    }
  for (; i8 < n; ++i8) {
    lo[0] = phi[i8] < lo[0] ? phi[i8] : lo[0];
    hi[0] = phi[i8] > hi[0] ? phi[i8] : hi[0];
  }
  float keyMin = lo[0], keyMax = hi[0];
  for (int l = 1; l < 8; ++l) {
    keyMin = lo[l] < keyMin ? lo[l] : keyMin;
    keyMax = hi[l] > keyMax ? hi[l] : keyMax;
  }
  const std::int32_t buckets = keyMax > keyMin ? static_cast<std::int32_t>(4 * n) : 1;
  const float scale = buckets > 1 ? static_cast<float>(buckets) / (keyMax - keyMin) : 0.f;
  const float lastBucket = static_cast<float>(buckets - 1);
  b.bucketStart.assign(static_cast<std::size_t>(buckets) + 1, 0);
  b.bucket.resize(n);
  std::int32_t* const bucket = b.bucket.data();
  std::int32_t* const start = b.bucketStart.data();
  // The buckets apart from the counts, so that this loop vectorises; a NaN goes to bucket 0.
  for (std::size_t i = 0; i < n; ++i) {
    const float f = (phi[i] - keyMin) * scale;
    bucket[i] = f > 0.f ? static_cast<std::int32_t>(std::min(f, lastBucket)) : 0;
  }
  for (std::size_t i = 0; i < n; ++i) ++start[bucket[i] + 1];
  for (std::int32_t k = 0; k < buckets; ++k) start[k + 1] += start[k];
  for (std::size_t i = 0; i < n; ++i) out[start[bucket[i]]++] = {phi[i], firstHit + static_cast<std::int32_t>(i)};
  // The buckets keep the input order (stable), and so does the insertion sort that finishes each
  // by phi: equal phis stay in the input's order, which is the hits' (loadPlaneByPhi). The last
  // key of the sorted part is kept in a register: read back from the store just made, it put the
  // store's forwarding latency on every key, and 91% of the keys (Upgrade 2 events) stay put.
  float last = out[0].phi;
  for (std::size_t i = 1; i < n; ++i) {
    const PhiKey v = out[i];
    if (!(v.phi < last)) {
      last = v.phi;
      continue;
    }
    std::size_t j = i;
    for (; j > 0 && v.phi < out[j - 1].phi; --j) out[j] = out[j - 1];
    out[j] = v;
  }
}

void loadPlaneByPhi(const EventHits& h, int plane, PlaneHits& p, std::vector<PhiKey>& order, PhiSortBuffers& sort) {
  const int begin = static_cast<int>(h.planePrefix[plane]), n = static_cast<int>(h.planePrefix[plane + 1]) - begin;
  order.resize(static_cast<std::size_t>(n));
  // The hits are in module order: each module's block sorted by phi, ties in hit order, so that
  // every backend loads the same.
  int split = 0;
  while (split < n && h.module[begin + split] == h.module[begin]) ++split;
  sortByPhi(h.phi.data() + begin, begin, static_cast<std::size_t>(split), order.data(), sort);
  sortByPhi(h.phi.data() + begin + split, begin + split, static_cast<std::size_t>(n - split), order.data() + split, sort);
  p.reserve(static_cast<std::size_t>(n));
  const bool timed = h.hasTimes();
  for (int i = 0; i < n; ++i) {
    const std::int32_t k = order[i].hit;
    p.x[i] = h.x[k];
    p.y[i] = h.y[k];
    p.z[i] = h.z[k];
    p.phi[i] = order[i].phi;
    p.hit[i] = k;
    p.module[i] = h.module[k];
  }
  if (timed)
    for (int i = 0; i < n; ++i) p.t[i] = h.t[order[i].hit];
  p.n = n;
  p.byPhi = true;
  setZRange(p);
  indexPhiBlocks(p);
}

void indexPhiBlocks(PlaneHits& p) {
  p.blocksFor = -1;
  if (!p.byPhi) return;
  const int split = firstOfSecondModule(p);
  p.blockLastPhi.reserve(static_cast<std::size_t>(p.n / kSortedBlock + 2));
  p.blockFrom[0] = 0;
  p.blockFrom[1] = indexSortedBlocks(p.phi.get(), split, p.blockLastPhi.get());
  p.blockFrom[2] = p.blockFrom[1] + indexSortedBlocks(p.phi.get() + split, p.n - split, p.blockLastPhi.get() + p.blockFrom[1]);
  p.blocksFor = p.n;
}

void reservePhi(EventHits& hits) { hits.phi.resize(hits.size() + kSlack); }
void trimPhi(EventHits& hits) { hits.phi.resize(hits.size()); }

}  // namespace velobench
