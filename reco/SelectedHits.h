#pragma once
// A subset of an event's hits, compacted by plane in hit order, for the closest-hit searches after
// the tracking (end extension, overlap and shared-hit seeds): they scan the hits they may take,
// not whole planes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "kernels/KernelSet.h"
#include "kernels/PaddedArray.h"
#include "reco/EventHits.h"
#include "reco/Tracking.h"

namespace velobench {

// The x order pays from this many selected hits per plane on average: below, its counting sort
// costs more than the scans it shortens (measured on the shared-hit seeds, then with a full sort by
// x: K = 2 overlays, about 40 free hits per plane, 22% slower with it; docs/occupancy.md).
inline constexpr int kXOrderMinHitsPerPlane = 64;

struct SelectedHits {
  std::vector<float> x, y, z;
  std::vector<float> t;                 // ns, only when the hits have times
  std::vector<std::int32_t> hit;        // index into EventHits
  std::vector<std::int32_t> available;  // 1 until taken (KernelSet::closestHit's flags)
  std::array<std::int32_t, kNumPlanes + 1> planeStart{};
  // Per plane, of the hits kept: the z range and the least distance from the beam axis (mm).
  std::array<float, kNumPlanes> zMin{}, zMax{}, rMin{};
  // With byX (select's xOrder, for --search window), each plane's hits are in fixed-width bins
  // of x, in hit order within a bin: binStart[plane][k] is the first hit (relative to the
  // plane's) of bin k or later, so the hits of an x window are found without a search.
  // Without it, each plane keeps the hit order (module by module).
  static constexpr int kXBins = 128;
  static constexpr float kXBinWidth = 1.f, kXMin = -64.f;  // mm; the hits outside fall in the end bins
  bool byX = false;
  std::array<std::array<std::int32_t, kXBins + 1>, kNumPlanes> binStart{};

  // Clamped as a float first (a NaN to bin 0), so that the conversion is defined; truncation is
  // the floor for the values > 0 it converts.
  static int xBinOf(float x) {
    const float f = (x - kXMin) * (1.f / kXBinWidth);
    return f > 0.f ? static_cast<int>(std::min(f, float(kXBins - 1))) : 0;
  }

  // [first, last) of the plane's hits that may have an x in [lo, hi]: with byX, those of the
  // bins [lo, hi] touches (every hit within, and some beside); without, the whole plane.
  std::pair<std::int32_t, std::int32_t> xRange(int plane, float lo, float hi) const {
    if (!byX) return {planeStart[plane], planeStart[plane + 1]};
    const auto& start = binStart[plane];
    return {planeStart[plane] + start[xBinOf(lo)], planeStart[plane] + start[xBinOf(hi) + 1]};
  }
  // The same for the x a line through (x, y, z) with slope tx has over the plane's z range,
  // within `reach` (mm; 1 um of slack for rounding): every hit within reach of the line.
  std::pair<std::int32_t, std::int32_t> xRangeOfLine(int plane, float x, float z, float tx, float reach) const {
    const auto [lo, hi] = xWindowOfLine(plane, x, z, tx, reach);
    return xRange(plane, lo, hi);
  }
  // That x window itself, [lo, hi] (mm).
  std::pair<float, float> xWindowOfLine(int plane, float x, float z, float tx, float reach) const {
    const float x0 = x + tx * (zMin[plane] - z), x1 = x + tx * (zMax[plane] - z), r = reach + 1e-3f;
    return {std::min(x0, x1) - r, std::max(x0, x1) + r};
  }

  // Whether a hit of the plane can lie within `reach` (mm) of the straight line through
  // (x, y, z) with slopes (tx, ty): not where the circle that holds the line's points over the
  // plane's z range, widened by the reach, lies inside the plane's innermost hit (a hit at radius
  // rho is at least rho - |m| from the circle's middle m; 1 um of slack for rounding). Most of
  // the end extension's searches towards the beam are refused here: the line passes the beam axis
  // closer than any hit. The circle's radius takes |tx| + |ty| for the slope's length, a bound
  // without a root: on the MDF events it lets 64.6% of the searches pass, the length 63.5%.
  bool mayReach(int plane, float x, float y, float z, float tx, float ty, float reach) const {
    if (planeStart[plane] == planeStart[plane + 1]) return false;
    const float dz = 0.5f * (zMin[plane] + zMax[plane]) - z;
    const float xm = x + tx * dz, ym = y + ty * dz;
    const float radius = (std::abs(tx) + std::abs(ty)) * 0.5f * (zMax[plane] - zMin[plane]) + reach + 1e-3f;
    const float inner = rMin[plane] - radius;  // |m| + radius >= rMin, without a second root
    return inner <= 0.f || xm * xm + ym * ym >= inner * inner;
  }

  // Keeps the hits h whose keep[h] is not 0, every one available; with xOrder, in bins of x (byX)
  // where they are kXOrderMinHitsPerPlane per plane or more. The kept indices are the backend's
  // selection (KernelSet::flaggedIndices), plane by plane.
  void select(const KernelSet& kernels, const EventHits& hits, const std::int32_t* keep, bool xOrder = false) {
    for (auto* v : {&x, &y, &z}) v->resize(hits.size());
    t.resize(hits.hasTimes() ? hits.size() : 0);
    hit.resize(hits.size() + kSlack);
    // Only the kept hits' positions are copied after, with each plane's z range and innermost
    // radius (the same minima and maxima in any order, so before the sort by x).
    std::int32_t n = 0;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      planeStart[plane] = n;
      n += kernels.flaggedIndices(keep, static_cast<int>(hits.planePrefix[plane]), static_cast<int>(hits.planePrefix[plane + 1]), hit.data() + n);
    }
    planeStart[kNumPlanes] = n;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      float lo = 1e30f, hi = -1e30f, r2 = 1e30f;
      for (auto k = planeStart[plane]; k < planeStart[plane + 1]; ++k) {
        const std::int32_t h = hit[k];
        const float hx = hits.x[h], hy = hits.y[h], hz = hits.z[h];
        x[k] = hx, y[k] = hy, z[k] = hz;
        lo = std::min(lo, hz);
        hi = std::max(hi, hz);
        r2 = std::min(r2, hx * hx + hy * hy);
      }
      zMin[plane] = lo, zMax[plane] = hi, rMin[plane] = std::sqrt(r2);
    }
    byX = xOrder && n >= kXOrderMinHitsPerPlane * kNumPlanes;
    if (byX) sortPlanesByXBin();
    if (!t.empty())
      for (std::int32_t k = 0; k < n; ++k) t[k] = hits.t[hit[k]];
    available.assign(static_cast<std::size_t>(n), 1);
  }

 private:
  // Each plane's hits by x bin, a stable counting sort through the scratch columns.
  void sortPlanesByXBin() {
    const std::size_t n = static_cast<std::size_t>(planeStart[kNumPlanes]);
    for (auto* v : {&m_x, &m_y, &m_z}) v->resize(n);
    m_hit.resize(n);
    m_bin.resize(n);
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      auto& start = binStart[plane];
      start.fill(0);
      const std::int32_t first = planeStart[plane], last = planeStart[plane + 1];
      for (std::int32_t k = first; k < last; ++k) ++start[(m_bin[k] = static_cast<std::uint8_t>(xBinOf(x[k]))) + 1];
      for (int b = 0; b < kXBins; ++b) start[b + 1] += start[b];
      auto fill = start;
      for (std::int32_t k = first; k < last; ++k) {
        const std::int32_t to = first + fill[m_bin[k]]++;
        m_x[to] = x[k], m_y[to] = y[k], m_z[to] = z[k], m_hit[to] = hit[k];
      }
    }
    // Only the first n are the selection's; the columns keep their size (every hit's).
    std::copy(m_x.begin(), m_x.end(), x.begin());
    std::copy(m_y.begin(), m_y.end(), y.begin());
    std::copy(m_z.begin(), m_z.end(), z.begin());
    std::copy(m_hit.begin(), m_hit.end(), hit.begin());
  }
  std::vector<float> m_x, m_y, m_z;
  std::vector<std::int32_t> m_hit;
  std::vector<std::uint8_t> m_bin;
};

// The hits on no track, collected once for the seeding steps that follow the tracking (overlap
// seeds, then shared-hit seeds): each clears `available` for the hits it takes, so a later step
// sees them taken, while `byPlane` keeps the hits as collected.
struct FreeHits {
  std::vector<std::int32_t> available;  // per EventHits index: 1 while on no track
  SelectedHits byPlane;

  // xOrder: byPlane in bins of x (SelectedHits::select) for the window search.
  void collect(const KernelSet& kernels, const EventHits& hits, const TrackList& tracks, bool xOrder = false) {
    available.assign(hits.size(), 1);
    for (std::int32_t h : tracks.hits) available[h] = 0;
    byPlane.select(kernels, hits, available.data(), xOrder);
  }
};

// A 3-hit track proposed by those seeding steps: hits in traversal order (decreasing z).
struct ScoredTriplet {
  float scatter;
  std::int32_t hits[3];
};

// Best first; ties by hit indices, so every backend makes the same choice (std::sort, unlike
// std::stable_sort, needs no buffer).
inline void sortBestFirst(std::vector<ScoredTriplet>& triplets) {
  std::sort(triplets.begin(), triplets.end(), [](const ScoredTriplet& l, const ScoredTriplet& r) {
    if (l.scatter != r.scatter) return l.scatter < r.scatter;
    return std::lexicographical_compare(l.hits, l.hits + 3, r.hits, r.hits + 3);
  });
}

}  // namespace velobench
