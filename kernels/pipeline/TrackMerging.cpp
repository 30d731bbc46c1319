#include "kernels/pipeline/TrackMerging.h"

#include <algorithm>
#include <cmath>

namespace velobench {

namespace {
// Straight line fitted (least squares) to hits [begin, end) of a track.
MergeWorkspace::End fitEnd(const EventHits& hits, const std::int32_t* h, int n) {
  double s = 0, sz = 0, szz = 0, sx = 0, sxz = 0, sy = 0, syz = 0;
  for (int i = 0; i < n; ++i) {
    const double z = hits.z[h[i]], x = hits.x[h[i]], y = hits.y[h[i]];
    s += 1, sz += z, szz += z * z, sx += x, sxz += x * z, sy += y, syz += y * z;
  }
  const double zMean = sz / s, det = szz - sz * zMean;
  MergeWorkspace::End e{};
  e.z = static_cast<float>(zMean);
  e.x = static_cast<float>(sx / s);
  e.y = static_cast<float>(sy / s);
  if (det > 1e-6) {
    e.tx = static_cast<float>((sxz - sz * sx / s) / det);
    e.ty = static_cast<float>((syz - sz * sy / s) / det);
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
  ws.next.assign(nTracks, -1);
  ws.prev.assign(nTracks, -1);
  ws.planeStart.assign(kNumPlanes + 1, 0);
  for (int t = 0; t < nTracks; ++t) {
    const std::int32_t* h = tracks.hits.data() + tracks.offset[t];
    const int n = static_cast<int>(tracks.offset[t + 1] - tracks.offset[t]);
    const int k = std::min(n, kEndHits);
    ws.head[t] = fitEnd(hits, h, k);
    ws.tail[t] = fitEnd(hits, h + n - k, k);
    ws.firstPlane[t] = planeOfModule(hits.module[h[0]]);
    ws.lastPlane[t] = planeOfModule(hits.module[h[n - 1]]);
    ++ws.planeStart[ws.firstPlane[t] + 1];
  }
  // Tracks bucketed by the plane they start at (counting sort).
  for (int p = 0; p < kNumPlanes; ++p) ws.planeStart[p + 1] += ws.planeStart[p];
  ws.byFirstPlane.resize(nTracks);
  {
    auto fill = ws.planeStart;
    for (int t = 0; t < nTracks; ++t) ws.byFirstPlane[fill[ws.firstPlane[t]]++] = t;
  }
  ws.pairs.clear();
  const float maxSlope2 = params.mergeMaxSlopeDifference * params.mergeMaxSlopeDifference;
  const float maxDist2 = params.mergeMaxDistance * params.mergeMaxDistance;
  for (int a = 0; a < nTracks; ++a) {
    const auto& ea = ws.tail[a];
    const int last = ws.lastPlane[a];
    for (int p = last - 1; p >= std::max(0, last - 1 - params.mergeMaxPlaneGap); --p) {
      for (auto i = ws.planeStart[p]; i < ws.planeStart[p + 1]; ++i) {
        const int b = ws.byFirstPlane[i];
        const auto& eb = ws.head[b];
        const float dtx = ea.tx - eb.tx, dty = ea.ty - eb.ty;
        if (dtx * dtx + dty * dty > maxSlope2) continue;
        const float zm = 0.5f * (ea.z + eb.z);
        const float dx = (ea.x + ea.tx * (zm - ea.z)) - (eb.x + eb.tx * (zm - eb.z));
        const float dy = (ea.y + ea.ty * (zm - ea.z)) - (eb.y + eb.ty * (zm - eb.z));
        const float d2 = dx * dx + dy * dy;
        if (d2 < maxDist2) ws.pairs.push_back({d2, a, b});
      }
    }
  }
  if (ws.pairs.empty()) return 0;
  std::sort(ws.pairs.begin(), ws.pairs.end(), [](const auto& l, const auto& r) {
    return l.distance != r.distance ? l.distance < r.distance : l.upstream < r.upstream;
  });
  int joins = 0;
  for (const auto& pr : ws.pairs) {
    if (ws.next[pr.upstream] >= 0 || ws.prev[pr.downstream] >= 0) continue;
    ws.next[pr.upstream] = pr.downstream;
    ws.prev[pr.downstream] = pr.upstream;
    ++joins;
  }
  // Chains in traversal order; the planes strictly decrease along a chain, so none is a cycle.
  auto& out = ws.merged;
  out.clear();
  for (int t = 0; t < nTracks; ++t) {
    if (ws.prev[t] >= 0) continue;
    float scatter = 0;
    for (int u = t; u >= 0; u = ws.next[u]) {
      out.hits.insert(out.hits.end(), tracks.hits.begin() + tracks.offset[u], tracks.hits.begin() + tracks.offset[u + 1]);
      scatter += tracks.scatter[u];
    }
    out.offset.push_back(static_cast<std::uint32_t>(out.hits.size()));
    out.scatter.push_back(scatter);
  }
  std::swap(out, tracks);
  return joins;
}

}  // namespace velobench
