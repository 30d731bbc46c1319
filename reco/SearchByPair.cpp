#include "reco/SearchByPair.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace velobench {

namespace {

constexpr float kPixelSigma = 0.055f / 3.4641016f;  // mm: 55 um pitch / sqrt(12)


// Calls f(hit) for the hits of `plane` whose phi is within `window` of `phi` (both ends of the
// sorted range when the window wraps around +-pi).
template <class F>
void forEachInPhiWindow(const EventHits& hits, const SearchByPairWorkspace& ws, int plane, float phi, float window, F&& f) {
  const std::int32_t* begin = ws.byPhi.data() + hits.planePrefix[plane];
  const std::int32_t* end = ws.byPhi.data() + hits.planePrefix[plane + 1];
  if (begin == end) return;
  const auto phiOf = [&](std::int32_t h) { return hits.phi[h]; };
  const auto visit = [&](float lo, float hi) {
    const std::int32_t* it = std::lower_bound(begin, end, lo, [&](std::int32_t h, float v) { return phiOf(h) < v; });
    for (; it != end && phiOf(*it) <= hi; ++it) f(*it);
  };
  constexpr float pi = std::numbers::pi_v<float>;
  visit(phi - window, phi + window);
  if (phi - window < -pi) visit(phi - window + 2 * pi, pi);
  if (phi + window > pi) visit(-pi, phi + window - 2 * pi);
}

}  // namespace

float straightLineChi2PerDof(const EventHits& hits, const std::int32_t* track, int n) {
  if (n < 3) return 0;
  // Least squares x = a + b z and y = c + d z.
  double s = 0, sz = 0, szz = 0, sx = 0, szx = 0, sy = 0, szy = 0;
  for (int i = 0; i < n; ++i) {
    const double z = hits.z[track[i]], x = hits.x[track[i]], y = hits.y[track[i]];
    s += 1, sz += z, szz += z * z, sx += x, szx += z * x, sy += y, szy += z * y;
  }
  const double det = s * szz - sz * sz;
  if (det == 0) return 0;
  const double b = (s * szx - sz * sx) / det, a = (sx - b * sz) / s;
  const double d = (s * szy - sz * sy) / det, c = (sy - d * sz) / s;
  double chi2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = hits.z[track[i]];
    const double dx = hits.x[track[i]] - (a + b * z), dy = hits.y[track[i]] - (c + d * z);
    chi2 += (dx * dx + dy * dy) / (double(kPixelSigma) * kPixelSigma);
  }
  return static_cast<float>(chi2 / (2 * n - 4));
}

void searchByPair(const EventHits& hits, const TrackingParameters& p, SearchByPairWorkspace& ws, TrackList& out) {
  out.clear();
  const std::size_t n = hits.size();
  ws.byPhi.resize(n);
  ws.used.assign(n, 0);
  for (int plane = 0; plane < kNumPlanes; ++plane) {
    const auto b = ws.byPhi.begin() + hits.planePrefix[plane], e = ws.byPhi.begin() + hits.planePrefix[plane + 1];
    for (auto it = b; it != e; ++it) *it = static_cast<std::int32_t>(hits.planePrefix[plane] + (it - b));
    std::sort(b, e, [&](std::int32_t i, std::int32_t j) { return hits.phi[i] < hits.phi[j]; });
  }
  const float window = p.sbpPhiWindow * std::numbers::pi_v<float> / 180.f;

  // Extends the seed (h0, h1) plane by plane in `step` (-1: towards smaller z); the track
  // found is left in ws.track. The line is taken from the last hit and the one two before it
  // (the seed pair at first): a lever arm of at least one plane gap, which two hits of one
  // plane's overlapping modules would not give. In a plane the closest hit of each of its two
  // modules is taken when inside the window: a track through the overlap of the two VELO halves
  // leaves a hit in both.
  const auto extend = [&](std::int32_t h0, std::int32_t h1, int plane, int step) {
    ws.track.assign({h0, h1});
    int missed = 0;
    for (plane += step; plane >= 0 && plane < kNumPlanes && missed < p.sbpMaxMissed; plane += step) {
      const std::size_t n = ws.track.size();
      const std::int32_t a = ws.track[n >= 3 ? n - 3 : n - 2], b = ws.track.back();
      const float dz = hits.z[b] - hits.z[a];
      if (dz == 0) break;
      const float tx = (hits.x[b] - hits.x[a]) / dz, ty = (hits.y[b] - hits.y[a]) / dz;
      const float zPlane = hits.planePrefix[plane] < hits.planePrefix[plane + 1] ? hits.z[hits.planePrefix[plane]] : 0.f;
      const float xp = hits.x[b] + tx * (zPlane - hits.z[b]), yp = hits.y[b] + ty * (zPlane - hits.z[b]);
      std::int32_t closest[2] = {-1, -1};
      float bestD2[2] = {0, 0};
      forEachInPhiWindow(hits, ws, plane, std::atan2(yp, xp), window, [&](std::int32_t h) {
        const float x = hits.x[b] + tx * (hits.z[h] - hits.z[b]), y = hits.y[b] + ty * (hits.z[h] - hits.z[b]);
        const float tol = p.sbpExtrapolationTolerance + p.sbpMaxScatter * std::abs(hits.z[h] - hits.z[b]);
        const float d2 = (hits.x[h] - x) * (hits.x[h] - x) + (hits.y[h] - y) * (hits.y[h] - y);
        const int side = hits.module[h] & 1;
        if (d2 < tol * tol && (closest[side] < 0 || d2 < bestD2[side])) closest[side] = h, bestD2[side] = d2;
      });
      if (closest[0] < 0 && closest[1] < 0) {
        ++missed;
        continue;
      }
      // Both modules' hits in the order the track meets them.
      if (closest[0] >= 0 && closest[1] >= 0 && (hits.z[closest[1]] - hits.z[closest[0]]) * float(step) < 0) std::swap(closest[0], closest[1]);
      for (std::int32_t h : closest)
        if (h >= 0) ws.track.push_back(h);
      missed = 0;
    }
  };

  // Forward tracks from the last plane towards the beam, then backward ones from the first
  // plane downstream on what is left.
  for (int step : {-1, +1}) {
    const int first = step < 0 ? kNumPlanes - 1 : 0;
    for (int p0 = first; p0 + step >= 0 && p0 + step < kNumPlanes; p0 += step) {
      const int p1 = p0 + step;
      for (std::uint32_t k0 = hits.planePrefix[p0]; k0 < hits.planePrefix[p0 + 1]; ++k0) {
        const std::int32_t h0 = ws.byPhi[k0];
        if (ws.used[h0]) continue;
        // Every pair of h0 is extended; a track of 4 or more hits beats a 3-hit one, then the
        // smallest chi2 per degree of freedom wins.
        ws.best.clear();
        float bestChi2 = 0;
        forEachInPhiWindow(hits, ws, p1, hits.phi[h0], window, [&](std::int32_t h1) {
          if (ws.used[h1]) return;
          const float dz = hits.z[h0] - hits.z[h1];
          if (dz == 0) return;
          const float tx = (hits.x[h0] - hits.x[h1]) / dz, ty = (hits.y[h0] - hits.y[h1]) / dz;
          if (std::abs(tx) > p.sbpMaxSlope || std::abs(ty) > p.sbpMaxSlope) return;
          // The direction of the step: a forward track's line comes closest to the beam axis
          // upstream of its hits (it flies away from its vertex towards larger z), a backward
          // track's downstream. This keeps the backward step from rebuilding pieces of forward
          // tracks out of the hits they left.
          const float t2 = tx * tx + ty * ty;
          if (t2 > 0) {
            const float zClosest = hits.z[h1] - (hits.x[h1] * tx + hits.y[h1] * ty) / t2;
            if ((zClosest - hits.z[h1]) * float(step) < 0) return;
          }
          // Speed flag: the seed's line must pass near the beam axis (prompt tracks).
          if (p.sbpMaxR2Beam > 0) {
            const float cross = hits.x[h0] * ty - hits.y[h0] * tx;
            if (t2 > 0 && cross * cross / t2 > p.sbpMaxR2Beam) return;
          }
          extend(h0, h1, p1, step);
          const int len = static_cast<int>(ws.track.size());
          if (len < 3) return;
          const float chi2 = straightLineChi2PerDof(hits, ws.track.data(), len);
          int usedHits = 0;
          for (auto h : ws.track) usedHits += ws.used[h];
          bool keep = len >= 4 ? chi2 < p.sbpMaxChi2PerHit && 2 * usedHits < len : usedHits == 0 && chi2 < p.sbpMaxChi2Short;
          if (keep && len == 3) {
            // A 3-hit track must span three consecutive planes (a gap multiplies the random
            // triplets) and point at the beam line, which a random triplet seldom does.
            const int gap = std::abs(planeOfModule(hits.module[ws.track[2]]) - planeOfModule(hits.module[ws.track[1]]));
            const float cross = hits.x[h1] * ty - hits.y[h1] * tx;
            keep = gap == 1 && (t2 == 0 || cross * cross / t2 < p.sbpMaxR2BeamShort);
          }
          const int bestLen = static_cast<int>(ws.best.size());
          const bool longer = std::min(len, 4) > std::min(bestLen, 4);  // 4 or more hits beat 3
          const bool same = std::min(len, 4) == std::min(bestLen, 4);
          if (keep && (longer || (same && (chi2 < bestChi2 || (chi2 == bestChi2 && len > bestLen))))) {
            ws.best = ws.track;
            bestChi2 = chi2;
          }
        });
        if (ws.best.empty()) continue;
        for (auto h : ws.best) ws.used[h] = 1;
        out.hits.insert(out.hits.end(), ws.best.begin(), ws.best.end());
        out.offset.push_back(static_cast<std::uint32_t>(out.hits.size()));
        out.scatter.push_back(bestChi2);
      }
    }
  }
}

}  // namespace velobench
