#include "reco/TrackMerging.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "reco/TrackTime.h"

namespace velobench {

namespace {
// Straight line fitted (least squares) to the n hits h[0..n) of a track. The determinant is
// taken times n (n szz - sz^2), so that the means and the slopes need one reciprocal each and no
// division waits on another: this runs twice per track. Inlined: called, it returned the End
// through the stack, and the copy read it back whole before its fields' stores had landed (a
// failed store forwarding, twice per track).
[[gnu::always_inline]] inline MergeWorkspace::End fitEnd(const EventHits& hits, const std::int32_t* h, int n) {
  double sz = 0, szz = 0, sx = 0, sxz = 0, sy = 0, syz = 0;
  for (int i = 0; i < n; ++i) {
    const double z = hits.z[h[i]], x = hits.x[h[i]], y = hits.y[h[i]];
    sz += z, szz += z * z, sx += x, sxz += x * z, sy += y, syz += y * z;
  }
  // 1/n from a table (n <= kEndHits; the same correctly rounded quotients): the divider is busy
  // enough with the determinant's.
  static constexpr double kInverse[] = {0.0, 1.0 / 1.0, 1.0 / 2.0, 1.0 / 3.0};
  const double s = n, invS = n < 4 ? kInverse[n] : 1.0 / s, det = s * szz - sz * sz;
  MergeWorkspace::End e{};
  e.z = static_cast<float>(sz * invS);
  e.x = static_cast<float>(sx * invS);
  e.y = static_cast<float>(sy * invS);
  if (det > 1e-6 * s) {
    const double invDet = 1.0 / det;
    e.tx = static_cast<float>((s * sxz - sz * sx) * invDet);
    e.ty = static_cast<float>((s * syz - sz * sy) * invDet);
  }
  return e;
}
}  // namespace

int mergeSplitTracks(const EventHits& hits, const TrackingParameters& params, MergeWorkspace& ws, TrackList& tracks) {
  const int nTracks = static_cast<int>(tracks.size());
  if (!params.mergeSegments || nTracks < 2) return 0;
  constexpr int kEndHits = 3;
  ws.head.resize(nTracks);
  ws.tail.resize(nTracks);
  ws.firstPlane.resize(nTracks);
  ws.lastPlane.resize(nTracks);
  ws.bucket.resize(nTracks);
  ws.next.assign(nTracks, -1);
  ws.prev.assign(nTracks, -1);
  // Tracks bucketed by the plane they start at, and in it by their head's slope dx/dz in bins at
  // least twice as wide as the slope cut, so that a tail meets the heads of two bins at most. The
  // bins span the same slopes however many: about one track in each of a plane's bins keeps both
  // the bins' prefix sum and the heads a tail tests short.
  const int slopeBins = std::clamp(static_cast<int>(std::bit_floor(static_cast<unsigned>(nTracks) / 16u)), 8, MergeWorkspace::kMaxSlopeBins);
  const float binWidth = 2.f * std::max(params.mergeMaxSlopeDifference, 1e-3f) * static_cast<float>(MergeWorkspace::kMaxSlopeBins / slopeBins);
  // By a reciprocal: the bins need only be monotonic in the slope, which a product by a positive
  // constant is, and three divisions a track waited on the divider.
  const float perBin = 1.f / binWidth;
  auto slopeBin = [&](float tx) {  // clamped as a float first (a NaN to bin 0)
    const float f = tx * perBin + 0.5f * static_cast<float>(slopeBins);
    return f > 0.f ? static_cast<int>(std::min(f, float(slopeBins - 1))) : 0;
  };
  ws.bucketStart.assign(kNumPlanes * slopeBins + 1, 0);
  const bool timed = usesTimes(hits, params);
  for (int t = 0; t < nTracks; ++t) {
    const std::int32_t* h = tracks.hits.data() + tracks.offset[t];
    const int n = static_cast<int>(tracks.offset[t + 1] - tracks.offset[t]);
    const int k = std::min(n, kEndHits);
    ws.head[t] = fitEnd(hits, h, k);
    ws.tail[t] = n > k ? fitEnd(hits, h + n - k, k) : ws.head[t];  // a track of kEndHits or fewer is its own two ends
    ws.firstPlane[t] = planeOfModule(hits.module[h[0]]);
    ws.lastPlane[t] = planeOfModule(hits.module[h[n - 1]]);
    ws.bucket[t] = ws.firstPlane[t] * slopeBins + slopeBin(ws.head[t].tx);
    ++ws.bucketStart[ws.bucket[t] + 1];
  }
  for (int k = 0; k < kNumPlanes * slopeBins; ++k) ws.bucketStart[k + 1] += ws.bucketStart[k];
  ws.byBucket.resize(nTracks);
  ws.fill.assign(ws.bucketStart.begin(), ws.bucketStart.end() - 1);
  for (int t = 0; t < nTracks; ++t) ws.byBucket[ws.fill[ws.bucket[t]]++] = t;
  ws.pairs.clear();
  auto timeOf = [&](int t) {
    return trackTimeOf(hits, tracks.hits.data() + tracks.offset[t], static_cast<int>(tracks.offset[t + 1] - tracks.offset[t])).t;
  };
  const float maxSlope2 = params.mergeMaxSlopeDifference * params.mergeMaxSlopeDifference;
  const float maxDist2 = params.mergeMaxDistance * params.mergeMaxDistance;
  for (int a = 0; a < nTracks; ++a) {
    const auto& ea = ws.tail[a];
    const int last = ws.lastPlane[a];
    // The bins of the heads whose slope can be within the cut (the margin for rounding).
    const int lo = slopeBin(ea.tx - params.mergeMaxSlopeDifference - 1e-6f), hi = slopeBin(ea.tx + params.mergeMaxSlopeDifference + 1e-6f);
    for (int p = last - 1; p >= std::max(0, last - 1 - params.mergeMaxPlaneGap); --p) {
      for (auto i = ws.bucketStart[p * slopeBins + lo]; i < ws.bucketStart[p * slopeBins + hi + 1]; ++i) {
        const int b = ws.byBucket[i];
        const auto& eb = ws.head[b];
        const float dtx = ea.tx - eb.tx, dty = ea.ty - eb.ty;
        if (dtx * dtx + dty * dty > maxSlope2) continue;
        const float zm = 0.5f * (ea.z + eb.z);
        const float dx = (ea.x + ea.tx * (zm - ea.z)) - (eb.x + eb.tx * (zm - eb.z));
        const float dy = (ea.y + ea.ty * (zm - ea.z)) - (eb.y + eb.ty * (zm - eb.z));
        const float d2 = dx * dx + dy * dy;
        if (!(d2 < maxDist2)) continue;
        // The times only of the pairs within both cuts (about 1 in 1,000 tracks at Upgrade 2
        // occupancy): for every track they had been 7% of the stage there (363.6 against 338.3 us).
        if (timed && !(std::abs(timeOf(a) - timeOf(b)) < params.timeWindow)) continue;
        ws.pairs.push_back({d2, a, b});
      }
    }
  }
  if (ws.pairs.empty()) return 0;
  std::sort(ws.pairs.begin(), ws.pairs.end(), [](const auto& l, const auto& r) {
    if (l.distance != r.distance) return l.distance < r.distance;
    return l.upstream != r.upstream ? l.upstream < r.upstream : l.downstream < r.downstream;
  });
  int joins = 0;
  for (const auto& pr : ws.pairs) {
    if (ws.next[pr.upstream] >= 0 || ws.prev[pr.downstream] >= 0) continue;
    ws.next[pr.upstream] = pr.downstream;
    ws.prev[pr.downstream] = pr.upstream;
    ++joins;
  }
  // Chains in traversal order; the planes strictly decrease along a chain, so none is a cycle.
  // The tracks joined to none are copied in runs.
  auto& out = ws.merged;
  out.clear();
  int run = 0;
  for (int t = 0; t < nTracks; ++t) {
    if (ws.prev[t] < 0 && ws.next[t] < 0) continue;
    out.appendFrom(tracks, run, t);
    run = t + 1;
    if (ws.prev[t] >= 0) continue;
    float scatter = 0;
    for (int u = t; u >= 0; u = ws.next[u]) {
      out.hits.insert(out.hits.end(), tracks.hits.begin() + tracks.offset[u], tracks.hits.begin() + tracks.offset[u + 1]);
      scatter += tracks.scatter[u];
    }
    out.offset.push_back(static_cast<std::uint32_t>(out.hits.size()));
    out.scatter.push_back(scatter);
  }
  out.appendFrom(tracks, run, nTracks);
  std::swap(out, tracks);
  return joins;
}

namespace {
// Marks in ws.mayGrow the tracks whose head may gain a hit: those with a takeable hit within
// reach of their head's line in one of the planes growEnd searches before it gives up (the
// maxSkippedPlanes + 1 planes above the head), by the backend's test of a plane's lines together
// (KernelSet::hitsNearLines). Exact: hits are only taken after this, so a track without such a
// hit finds none in growEnd; the cut's relative slack of 1e-3 covers any difference in rounding.
// On the MDF events 10 of 260 tracks an event pass, and the search per track, a plane at a time
// with its branches and calls, had cost 30 ns a track (TSC in a throwaway build). At K = 8
// overlays and on Upgrade 2 too this is faster than the windowed search of every head.
void markTracksThatMayGrow(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, const TrackList& tracks,
                           MergeWorkspace& ws) {
  const int nTracks = static_cast<int>(tracks.size());
  const int reachPlanes = params.maxSkippedPlanes + 1;
  ws.mayGrow.assign(nTracks, 0);
  ws.headPlane.resize(nTracks);
  ws.headSecond.resize(nTracks);
  // Each track's head and the hit that gives its line (as growEnd finds them), counted by the
  // first plane above the head (kNumPlanes: a track of one z, which does not grow).
  auto& start = ws.probeStart;
  start.fill(0);
  for (int t = 0; t < nTracks; ++t) {
    const std::int32_t* h = tracks.hits.data() + tracks.offset[t];
    const float z0 = hits.z[h[0]];
    const int length = ws.length[t];
    std::int32_t b = -1;
    for (int k = 1; k < length; ++k)
      if (std::abs(hits.z[h[k]] - z0) > 1.f) {
        b = h[k];
        break;
      }
    const int plane = b < 0 ? kNumPlanes : planeOfModule(hits.module[h[0]]) + 1;
    ws.headSecond[t] = b;
    ws.headPlane[t] = plane;
    ++start[plane + 1];
  }
  for (int p = 0; p <= kNumPlanes; ++p) start[p + 1] += start[p];
  // The lines in the order of those planes: the lines that reach plane p are then those of the
  // reachPlanes planes up to p, one range, each line stored once.
  const std::size_t nLines = static_cast<std::size_t>(start[kNumPlanes]);
  for (auto* v : {&ws.probeX, &ws.probeY, &ws.probeZ, &ws.probeTx, &ws.probeTy, &ws.sortedX, &ws.sortedY, &ws.sortedZ, &ws.sortedTx, &ws.sortedTy})
    v->resize(nLines);
  for (auto* v : {&ws.probeTrack, &ws.probeNear, &ws.probeBinLo, &ws.probeBinHi, &ws.sortedTrack, &ws.sortedBinLo, &ws.sortedBinHi}) v->resize(nLines);
  auto fill = start;
  for (int t = 0; t < nTracks; ++t) {
    const int plane = ws.headPlane[t];
    if (plane >= kNumPlanes) continue;
    const std::int32_t a = tracks.hits[tracks.offset[t]], b = ws.headSecond[t];
    const float dz = hits.z[a] - hits.z[b];
    const std::int32_t i = fill[plane]++;
    ws.probeX[i] = hits.x[a], ws.probeY[i] = hits.y[a], ws.probeZ[i] = hits.z[a];
    ws.probeTx[i] = (hits.x[a] - hits.x[b]) / dz, ws.probeTy[i] = (hits.y[a] - hits.y[b]) / dz;
    ws.probeTrack[i] = t;
  }
  const SelectedHits& c = ws.takeable;
  const float cut = params.maxScatterExtending * 1.001f, reach = std::sqrt(cut);
  auto test = [&](std::int32_t hitsBegin, std::int32_t hitsEnd, std::int32_t first, int n, const float* x, const float* y, const float* z,
                  const float* tx, const float* ty, const std::int32_t* track) {
    kernels.hitsNearLines(c.x.data() + hitsBegin, c.y.data() + hitsBegin, c.z.data() + hitsBegin, hitsEnd - hitsBegin, x + first, y + first,
                          z + first, tx + first, ty + first, n, cut, ws.probeNear.data() + first);
    for (std::int32_t i = first; i < first + n; ++i) ws.mayGrow[track[i]] |= std::uint8_t(ws.probeNear[i]);
  };
  for (int p = 0; p < kNumPlanes; ++p) {
    const std::int32_t first = start[std::max(0, p - reachPlanes + 1)], n = start[p + 1] - first;
    if (n == 0) continue;
    if (!c.byX) {  // every line against every hit
      test(c.planeStart[p], c.planeStart[p + 1], first, n, ws.probeX.data(), ws.probeY.data(), ws.probeZ.data(), ws.probeTx.data(),
           ws.probeTy.data(), ws.probeTrack.data());
      continue;
    }
    // With the x bins (many takeable hits a plane), the lines in the order of the first bin each
    // reaches (a counting sort), a vector of them against the hits of the bins any of them
    // reaches: their own windows and some beside, where all against all grew with the square of
    // the occupancy (the scalar backend's Upgrade 2 merging stage 1.5 ms slower).
    auto& count = ws.probeBinStart;
    count.fill(0);
    for (std::int32_t i = first; i < first + n; ++i) {
      const auto [lo, hi] = c.xWindowOfLine(p, ws.probeX[i], ws.probeZ[i], ws.probeTx[i], reach);
      ws.probeBinLo[i] = SelectedHits::xBinOf(lo);
      ws.probeBinHi[i] = SelectedHits::xBinOf(hi);
      ++count[ws.probeBinLo[i] + 1];
    }
    for (int b = 0; b < SelectedHits::kXBins; ++b) count[b + 1] += count[b];
    for (std::int32_t i = first; i < first + n; ++i) {
      const std::int32_t k = first + count[ws.probeBinLo[i]]++;
      ws.sortedX[k] = ws.probeX[i], ws.sortedY[k] = ws.probeY[i], ws.sortedZ[k] = ws.probeZ[i];
      ws.sortedTx[k] = ws.probeTx[i], ws.sortedTy[k] = ws.probeTy[i];
      ws.sortedTrack[k] = ws.probeTrack[i], ws.sortedBinLo[k] = ws.probeBinLo[i], ws.sortedBinHi[k] = ws.probeBinHi[i];
    }
    const auto& binStart = c.binStart[p];
    for (std::int32_t k = first; k < first + n; k += kernels.lanes) {
      const int m = std::min<std::int32_t>(kernels.lanes, first + n - k);
      int hiBin = ws.sortedBinHi[k];
      for (int l = 1; l < m; ++l) hiBin = std::max(hiBin, ws.sortedBinHi[k + l]);
      test(c.planeStart[p] + binStart[ws.sortedBinLo[k]], c.planeStart[p] + binStart[hiBin + 1], k, m, ws.sortedX.data(), ws.sortedY.data(),
           ws.sortedZ.data(), ws.sortedTx.data(), ws.sortedTy.data(), ws.sortedTrack.data());
    }
  }
}

// Grows one end of track t plane by plane (step +1: the head, towards larger z; -1: the tail)
// along the line through its two outermost hits of distinct z. Returns the hits added, which
// are appended to `added` as (track, hit) pairs in the order found.
int growEnd(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, const TrackList& tracks, MergeWorkspace& ws,
            int t, int step, std::vector<std::int32_t>& added) {
  const std::int32_t* h = tracks.hits.data() + tracks.offset[t];
  const int n = ws.length[t];
  std::int32_t a = step > 0 ? h[0] : h[n - 1], b = -1;
  for (int k = 1; k < n && b < 0; ++k) {
    const std::int32_t c = step > 0 ? h[k] : h[n - 1 - k];
    if (std::abs(hits.z[c] - hits.z[a]) > 1.f) b = c;
  }
  if (b < 0) return 0;
  // With times, the hits must agree with the track's time (its hits' beam times on its line).
  TimeGate gate{};
  const bool timed = usesTimes(hits, params);
  if (timed) {
    const TrackTime tt = trackTimeOf(hits, h, n);
    gate = {nullptr, tt.t, tt.zBeam, tt.flightPerZ, params.timeWindow};
  }
  int count = 0;
  const float reach = std::sqrt(params.maxScatterExtending);
  float tx = (hits.x[a] - hits.x[b]) / (hits.z[a] - hits.z[b]), ty = (hits.y[a] - hits.y[b]) / (hits.z[a] - hits.z[b]);
  for (int plane = planeOfModule(hits.module[a]) + step, skipped = 0; plane >= 0 && plane < kNumPlanes && skipped <= params.maxSkippedPlanes;
       plane += step) {
    // The search runs over the plane's hits that may be taken (compacted once per event).
    auto& c = ws.takeable;
    if (!c.mayReach(plane, hits.x[a], hits.y[a], hits.z[a], tx, ty, reach)) {
      ++skipped;
      continue;
    }
    // Whole, or with --search window the x range within reach of the line.
    const auto [begin, end] = c.xRangeOfLine(plane, hits.x[a], hits.z[a], tx, reach);
    gate.t = timed ? c.t.data() + begin : nullptr;
    const int j = kernels.closestHit(c.x.data() + begin, c.y.data() + begin, c.z.data() + begin, c.available.data() + begin, end - begin,
                                  hits.x[a], hits.y[a], hits.z[a], tx, ty, params.maxScatterExtending, timed ? &gate : nullptr);
    if (j < 0) {
      ++skipped;
      continue;
    }
    const std::int32_t taken = c.hit[begin + j];
    // A 3-hit track takes another's hit only where the hit fits its line better than that track's
    // third hit fits its pair's (their scatters, both squared distances): a real particle's
    // well-fitted 3-hit track keeps its hit (a From B particle's on the shared Bs->phi phi events).
    if (n == 3 && ws.owner[taken] >= 0) {
      const float dz = hits.z[taken] - hits.z[a];
      const float dx = hits.x[a] + tx * dz - hits.x[taken], dy = hits.y[a] + ty * dz - hits.y[taken];
      if (tracks.scatter[ws.owner[taken]] < dx * dx + dy * dy) {
        ++skipped;
        continue;
      }
    }
    c.available[begin + j] = 0;
    if (const std::int32_t o = ws.owner[taken]; o >= 0) {  // dissolve the 3-hit track that held it
      ws.dropped[o] = 1;
      for (auto k = tracks.offset[o]; k < tracks.offset[o + 1]; ++k) ws.owner[tracks.hits[k]] = -1;
    }
    ws.owner[taken] = t;
    added.push_back(t);
    added.push_back(taken);
    ++count;
    b = a;
    a = taken;
    tx = (hits.x[a] - hits.x[b]) / (hits.z[a] - hits.z[b]), ty = (hits.y[a] - hits.y[b]) / (hits.z[a] - hits.z[b]);
    skipped = 0;
  }
  return count;
}

// Groups (track, hit) pairs by track: hits of track t end up in out[start[t], start[t+1]).
void groupByTrack(const std::vector<std::int32_t>& pairs, int nTracks, std::vector<std::int32_t>& start, std::vector<std::int32_t>& fill,
                  std::vector<std::int32_t>& out) {
  start.assign(nTracks + 1, 0);
  for (std::size_t k = 0; k < pairs.size(); k += 2) ++start[pairs[k] + 1];
  for (int t = 0; t < nTracks; ++t) start[t + 1] += start[t];
  out.resize(pairs.size() / 2);
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); k += 2) out[fill[pairs[k]]++] = pairs[k + 1];
}
}  // namespace

int extendTrackEnds(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, MergeWorkspace& ws, TrackList& tracks) {
  const int nTracks = static_cast<int>(tracks.size());
  if (!params.extendEnds || nTracks == 0) return 0;
  ws.owner.assign(hits.size(), -1);
  ws.length.resize(nTracks);
  ws.dropped.assign(nTracks, 0);
  ws.order.resize(nTracks);
  // With the owner, whether a hit may be taken (the last track to hold a hit is its owner): the
  // selection then reads one flag a hit, in order, not an owner and then its length.
  ws.mayTake.assign(hits.size(), 1);
  {
    // In locals: the members were reloaded after each store.
    std::int32_t* owner = ws.owner.data();
    std::int32_t* length = ws.length.data();
    std::int32_t* mayTake = ws.mayTake.data();
    const std::int32_t* trackHits = tracks.hits.data();
    const std::uint32_t* offset = tracks.offset.data();
    for (int t = 0; t < nTracks; ++t) {
      const std::uint32_t begin = offset[t], end = offset[t + 1];
      length[t] = static_cast<std::int32_t>(end - begin);
      const std::int32_t lends = end - begin == 3;
      for (auto k = begin; k < end; ++k) {
        owner[trackHits[k]] = t;
        mayTake[trackHits[k]] = lends;
      }
    }
  }
  // Free hits, and those of 3-hit tracks, may be taken.
  ws.takeable.select(kernels, hits, ws.mayTake.data(), params.search == Search::Window);
  // Longest first, ties in track order: a counting sort on the length (capped; order among
  // the longest does not matter), which allocates nothing once warm; the 3-hit tracks then sorted.
  constexpr int kLengthBuckets = 64;
  ws.fill.assign(kLengthBuckets + 1, 0);
  auto bucket = [&](int t) { return kLengthBuckets - 1 - std::min(ws.length[t], kLengthBuckets - 1); };
  for (int t = 0; t < nTracks; ++t) ++ws.fill[bucket(t) + 1];
  for (int k = 0; k < kLengthBuckets; ++k) ws.fill[k + 1] += ws.fill[k];
  for (int t = 0; t < nTracks; ++t) ws.order[ws.fill[bucket(t)]++] = t;
  ws.addedHead.clear();
  ws.addedTail.clear();
  markTracksThatMayGrow(kernels, hits, params, tracks, ws);
  // The 3-hit tracks come last: they grow after the longer ones have taken what they reach. Of
  // them only those that may grow are visited, by their hits rather than in track order (the
  // backends and the two searches list the same tracks in different orders): their heads then
  // come in plane order, hits being listed by plane, and they grow only upwards, so none reaches
  // the hits of one before it, and none dissolves a 3-hit track that grew.
  constexpr int kBucket3 = kLengthBuckets - 1 - 3;  // each bucket's end is in fill once placed
  const auto first3 = ws.order.begin() + ws.fill[kBucket3 - 1];
  const auto last3 = std::remove_if(first3, ws.order.begin() + ws.fill[kBucket3], [&](int t) { return !ws.mayGrow[t]; });
  {
    const std::int32_t* trackHits = tracks.hits.data();
    const std::uint32_t* offset = tracks.offset.data();
    std::sort(first3, last3, [&](int l, int r) {
      return std::lexicographical_compare(trackHits + offset[l], trackHits + offset[l] + 3, trackHits + offset[r], trackHits + offset[r] + 3);
    });
  }
  int added = 0;
  for (auto it = ws.order.begin(); it != last3; ++it) {
    const int t = *it;
    if (ws.dropped[t]) continue;
    if (ws.mayGrow[t]) added += growEnd(kernels, hits, params, tracks, ws, t, +1, ws.addedHead);
    // A 3-hit track's low-z end is where the tracking's own extension gave up.
    if (params.extendLowZEnds && ws.length[t] > 3) added += growEnd(kernels, hits, params, tracks, ws, t, -1, ws.addedTail);
  }
  if (added == 0) return 0;
  // Rebuild in traversal order: new head hits (largest z first), the old hits, new tail hits.
  groupByTrack(ws.addedHead, nTracks, ws.headStart, ws.fill, ws.headHits);
  groupByTrack(ws.addedTail, nTracks, ws.tailStart, ws.fill, ws.tailHits);
  // The tracks left as they were are copied in runs.
  auto& out = ws.merged;
  out.clear();
  int run = 0;
  for (int t = 0; t < nTracks; ++t) {
    if (!ws.dropped[t] && ws.headStart[t + 1] == ws.headStart[t] && ws.tailStart[t + 1] == ws.tailStart[t]) continue;
    out.appendFrom(tracks, run, t);
    run = t + 1;
    if (ws.dropped[t]) continue;
    for (auto k = ws.headStart[t + 1]; k-- > ws.headStart[t];) out.hits.push_back(ws.headHits[k]);
    out.hits.insert(out.hits.end(), tracks.hits.begin() + tracks.offset[t], tracks.hits.begin() + tracks.offset[t + 1]);
    out.hits.insert(out.hits.end(), ws.tailHits.begin() + ws.tailStart[t], ws.tailHits.begin() + ws.tailStart[t + 1]);
    out.offset.push_back(static_cast<std::uint32_t>(out.hits.size()));
    out.scatter.push_back(tracks.scatter[t]);
  }
  out.appendFrom(tracks, run, nTracks);
  std::swap(out, tracks);
  return added;
}

}  // namespace velobench
