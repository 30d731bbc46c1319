#include "reco/OverlapSeeding.h"

#include <cmath>
#include <utility>

#include "kernels/PaddedArray.h"
#include "reco/TrackTime.h"

namespace velobench {

int partPlaneByModule(const EventHits& hits, const SelectedHits& f, int plane, OverlapSeedWorkspace& ws) {
  const std::int32_t begin = f.planeStart[plane], end = f.planeStart[plane + 1];
  const int firstModule = 2 * plane;
  const std::size_t n = static_cast<std::size_t>(end - begin) + kSlack;
  for (auto* v : {&ws.firstModuleHits, &ws.otherHit, &ws.othersBefore}) v->resize(n);
  for (auto* v : {&ws.otherX, &ws.otherY}) v->resize(n);
  // Every hit written to both lists, each count moved by its module: no branch on it. One loop
  // over the plane's hits (in bin order), the bins' starts read off the running count after: a
  // loop per bin, of a few hits at most, ended in a mispredicted exit 128 times a plane.
  std::int32_t firstCount = 0, others = 0;
  for (std::int32_t k = begin; k < end; ++k) {
    const bool first = hits.module[f.hit[k]] == firstModule;
    ws.othersBefore[k - begin] = others;
    ws.firstModuleHits[firstCount] = k;
    ws.otherX[others] = f.x[k];
    ws.otherY[others] = f.y[k];
    ws.otherHit[others] = k;
    firstCount += first;
    others += !first;
  }
  ws.othersBefore[end - begin] = others;
  const auto& start = f.binStart[plane];
  for (int bin = 0; bin <= SelectedHits::kXBins; ++bin) ws.otherStart[bin] = ws.othersBefore[start[bin]];
  return firstCount;
}

int seedOverlapPairs(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free,
                     OverlapSeedWorkspace& ws, TrackList& tracks) {
  if (!params.overlapSeeds) return 0;
  ws.triplets.clear();
  auto& available = free.available;
  const auto& f = free.byPlane;
  const float window = params.overlapSeedWindow;
  const bool timed = usesTimes(hits, params);
  const float reach = std::sqrt(params.maxScatterOverlapSeed);
  ws.inWindow.resize(f.x.size() + kSlack);
  for (int plane = 0; plane < kNumPlanes; ++plane) {
    const std::int32_t begin = f.planeStart[plane], end = f.planeStart[plane + 1];
    // The pairs: a hit a of the plane's first module (2 plane) with a hit b of its second. In hit
    // order the first module's hits come first and b is any of the rest. In x order (--search
    // window) the modules' hits share the bins: they are parted here, the first's listed and the
    // second's copied with their own bin starts, so that b is one of the other module within a's
    // x window (at K = 8 overlays the window tested 29.5 hits of both modules for 0.4 of the
    // other's in the box, and looked up the module of each hit in the box).
    std::int32_t firstCount = 0;
    const std::int32_t* firstHits = nullptr;  // with byX, the first module's hits (indices into f)
    if (f.byX) {
      firstCount = partPlaneByModule(hits, f, plane, ws);
      firstHits = ws.firstModuleHits.data();
    }
    std::int32_t second = begin;
    if (!f.byX)
      while (second < end && hits.module[f.hit[second]] == hits.module[f.hit[begin]]) ++second;
    const std::int32_t aCount = f.byX ? firstCount : second - begin;
    for (std::int32_t k = 0; k < aCount; ++k) {
      const std::int32_t ia = f.byX ? firstHits[k] : begin + k;
      // The window first, in lanes, over the other module's hits of a's x bins (with byX) or of
      // the plane.
      std::int32_t bBegin = second, bEnd = end;
      const float* bx = f.x.data();
      const float* by = f.y.data();
      if (f.byX) {
        bBegin = ws.otherStart[SelectedHits::xBinOf(f.x[ia] - window)];
        bEnd = ws.otherStart[SelectedHits::xBinOf(f.x[ia] + window) + 1];
        bx = ws.otherX.data(), by = ws.otherY.data();
      }
      const int inWindow = kernels.hitsInBox(bx + bBegin, by + bBegin, bEnd - bBegin, f.x[ia], f.y[ia], window, ws.inWindow.data());
      for (int q = 0; q < inWindow; ++q) {
        const std::int32_t ib = f.byX ? ws.otherHit[bBegin + ws.inWindow[q]] : bBegin + ws.inWindow[q];
        const float dz = f.z[ib] - f.z[ia];
        if (std::abs(dz) < 1.f) continue;  // the two modules of a plane are 12.5 mm apart
        const std::int32_t a = f.hit[ia], b = f.hit[ib];
        const std::int32_t down = dz > 0 ? b : a, up = dz > 0 ? a : b;  // larger z, smaller z
        const float tx = (f.x[ib] - f.x[ia]) / dz, ty = (f.y[ib] - f.y[ia]) / dz;
        // With times: the pair's beam times agree, and the third hit's with their mean.
        TimeGate gate{};
        if (timed) {
          const std::int32_t pair[2] = {a, b};
          const TrackTime tt = trackTimeOf(hits, a, b, pair, 2);
          if (!(std::abs(tt.beamTime(hits.z[a], hits.t[a]) - tt.beamTime(hits.z[b], hits.t[b])) < params.timeWindow)) continue;
          gate = {nullptr, tt.t, tt.zBeam, tt.flightPerZ, params.timeWindow};
        }
        // The third hit in the next plane on either side, from the pair's nearer hit.
        for (const int step : {+1, -1}) {
          const int other = plane + step;
          if (other < 0 || other >= kNumPlanes) continue;
          const std::int32_t from = step > 0 ? down : up;
          if (!f.mayReach(other, hits.x[from], hits.y[from], hits.z[from], tx, ty, reach)) continue;
          const auto [ob, oEnd] = f.xRangeOfLine(other, hits.x[from], hits.z[from], tx, reach);
          gate.t = timed ? f.t.data() + ob : nullptr;
          const int j = kernels.closestHit(f.x.data() + ob, f.y.data() + ob, f.z.data() + ob, f.available.data() + ob, oEnd - ob,
                                        hits.x[from], hits.y[from], hits.z[from], tx, ty, params.maxScatterOverlapSeed,
                                        timed ? &gate : nullptr);
          if (j < 0) continue;
          const std::int32_t c = f.hit[ob + j];
          const float ex = hits.x[from] + tx * (hits.z[c] - hits.z[from]) - hits.x[c];
          const float ey = hits.y[from] + ty * (hits.z[c] - hits.z[from]) - hits.y[c];
          const float scatter = ex * ex + ey * ey;
          ws.triplets.push_back(step > 0 ? ScoredTriplet{scatter, {c, down, up}} : ScoredTriplet{scatter, {down, up, c}});
        }
      }
    }
  }
  sortBestFirst(ws.triplets);
  int added = 0;
  for (const auto& t : ws.triplets) {
    if (!available[t.hits[0]] || !available[t.hits[1]] || !available[t.hits[2]]) continue;
    for (std::int32_t h : t.hits) {
      available[h] = 0;
      tracks.hits.push_back(h);
    }
    tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
    tracks.scatter.push_back(t.scatter);
    ++added;
  }
  return added;
}

}  // namespace velobench
