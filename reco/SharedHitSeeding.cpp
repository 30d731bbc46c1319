#include "reco/SharedHitSeeding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "events/Geometry.h"
#include "kernels/PaddedArray.h"
#include "reco/TrackTime.h"

namespace velobench {

namespace {
constexpr float kNoSlope = std::numeric_limits<float>::quiet_NaN();  // a track without a second z

// [lo, hi]: the slopes within reach of 0 and, unless the track's slope is kNoSlope or the opening
// is 0 (none), within the opening of it; lo > hi where none is.
std::pair<float, float> slopeInterval(float trackSlope, float reach, float opening) {
  if (!(opening > 0.f) || std::isnan(trackSlope)) return {-reach, reach};
  return {std::max(-reach, trackSlope - opening), std::min(reach, trackSlope + opening)};
}
}  // namespace

int seedFromTrackFirstHits(const KernelSet& kernels, const EventHits& hits, const TrackingParameters& params, FreeHits& free, SharedHitSeedWorkspace& ws,
                           TrackList& tracks) {
  if (!params.sharedHitSeeds) return 0;
  // The first hit of every track and the slopes to its next hit in z (the track's first segment),
  // by plane (a counting sort). A track's planes never increase along its hits (traversal order,
  // reco/Tracking.h), so both hits are found from its end back, up to the hit whose plane and the
  // ones above lie wholly above the best so far (zFloor): a few hits a track, where the scans of
  // every hit took 2.8 us of the MDF events' merging stage, 34.6 (avx512, Zen 5 VM).
  std::array<float, kNumPlanes + 1> zFloor;  // the least z of the event's hits in plane p or above
  zFloor[kNumPlanes] = std::numeric_limits<float>::infinity();
  for (int p = kNumPlanes - 1; p >= 0; --p) {
    // Four running minima: one waits on the compare's latency at every hit.
    float m[4] = {zFloor[p + 1], zFloor[p + 1], zFloor[p + 1], zFloor[p + 1]};
    std::uint32_t k = hits.planePrefix[p];
    for (; k + 4 <= hits.planePrefix[p + 1]; k += 4)
      for (int l = 0; l < 4; ++l) m[l] = std::min(m[l], hits.z[k + l]);
    for (; k < hits.planePrefix[p + 1]; ++k) m[0] = std::min(m[0], hits.z[k]);
    zFloor[p] = std::min(std::min(m[0], m[1]), std::min(m[2], m[3]));
  }
  ws.firstStart.fill(0);
  ws.firstHit.resize(tracks.size());
  ws.firstTx.resize(tracks.size());
  ws.firstTy.resize(tracks.size());
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    const std::int32_t* const h = tracks.hits.data() + tracks.offset[t];
    const int n = static_cast<int>(tracks.offset[t + 1] - tracks.offset[t]);
    auto floorAt = [&](int k) { return zFloor[planeOfModule(hits.module[h[k]])]; };
    // The lowest hit, the earliest of equals (so <= going back), as a scan of every hit gives.
    std::int32_t first = h[n - 1];
    float zFirst = hits.z[first];
    for (int k = n - 2; k >= 0 && !(floorAt(k) > zFirst); --k) {
      const float z = hits.z[h[k]];
      if (z <= zFirst) first = h[k], zFirst = z;
    }
    std::int32_t second = -1;  // the lowest hit more than 1 mm above the first (not its overlap partner)
    float zSecond = std::numeric_limits<float>::infinity();
    for (int k = n - 1; k >= 0 && !(floorAt(k) > zSecond); --k) {
      const float z = hits.z[h[k]];
      if (z > zFirst + 1.f && z <= zSecond) second = h[k], zSecond = z;
    }
    ws.firstHit[t] = first;
    ws.firstTx[t] = ws.firstTy[t] = kNoSlope;
    if (second >= 0) {
      const float dz = hits.z[second] - hits.z[first];
      ws.firstTx[t] = (hits.x[second] - hits.x[first]) / dz;
      ws.firstTy[t] = (hits.y[second] - hits.y[first]) / dz;
    }
    ++ws.firstStart[planeOfModule(hits.module[first]) + 1];
  }
  for (int p = 0; p < kNumPlanes; ++p) ws.firstStart[p + 1] += ws.firstStart[p];
  ws.firstByPlane.resize(tracks.size());
  {
    auto next = ws.firstStart;
    for (std::size_t t = 0; t < tracks.size(); ++t) ws.firstByPlane[next[planeOfModule(hits.module[ws.firstHit[t]])]++] = std::int32_t(t);
  }
  auto& available = free.available;  // may hold hits taken since: the take below checks them
  const SelectedHits& f = free.byPlane;
  ws.triplets.clear();
  const float maxSlope = params.sharedHitSeedMaxSlope, cut = params.maxScatterSharedHitSeed, reachX = std::sqrt(cut);
  const bool timed = usesTimes(hits, params);
  // From the shared hit c (plane p-2) and a free hit b (p-1) out to the free hits a of plane p:
  // there are fewer first hits than free ones. Both searches are the backend's
  // (kernels/SharedHitPairs-inl.h): few hits pass either.
  ws.passingB.resize(hits.size() + kSlack);
  for (auto* v : {&ws.pairB, &ws.aBegin, &ws.aEnd}) v->resize(hits.size());
  const float reach = sharedHitPairReach(params), opening = params.sharedHitSeedMaxOpening;
  for (int plane = 2; plane < kNumPlanes; ++plane) {
    if (f.planeStart[plane + 1] == f.planeStart[plane] || f.planeStart[plane] == f.planeStart[plane - 1]) continue;
    for (std::int32_t ic = ws.firstStart[plane - 2]; ic < ws.firstStart[plane - 1]; ++ic) {
      const std::int32_t track = ws.firstByPlane[ic], c = ws.firstHit[track];
      const float cx = hits.x[c], cy = hits.y[c], cz = hits.z[c];
      // The slopes from c that b may have: within the pair's reach of 0, and within the opening of
      // the track's first segment.
      const auto [loX, hiX] = slopeInterval(ws.firstTx[track], reach, opening);
      const auto [loY, hiY] = slopeInterval(ws.firstTy[track], reach, opening);
      if (!(loX <= hiX && loY <= hiY)) continue;
      const float mx = 0.5f * (loX + hiX), my = 0.5f * (loY + hiY), wx = 0.5f * (hiX - loX), wy = 0.5f * (hiY - loY);
      // Those slopes over the z range of plane p-1 (and 0, so that either sign of dz is covered):
      // the x range of b (1 um of slack for rounding).
      const float d0 = f.zMin[plane - 1] - cz, d1 = f.zMax[plane - 1] - cz;
      const float e0 = loX * d0, e1 = hiX * d0, e2 = loX * d1, e3 = hiX * d1;
      const auto [jBegin, jEnd] = f.xRange(plane - 1, cx + std::min({0.f, e0, e1, e2, e3}) - 1e-3f, cx + std::max({0.f, e0, e1, e2, e3}) + 1e-3f);
      const int passing = kernels.hitsInCone(f.x.data() + jBegin, f.y.data() + jBegin, f.z.data() + jBegin, jEnd - jBegin, cx, cy, cz, mx,
                                             my, wx, wy, ws.passingB.data());
      if (passing == 0) continue;  // two thirds of the first hits on the MDF events, 0.42 at K = 4 overlays
      // The x part of the cut, (vx da - ux dc)^2 < cut da^2 with v = c - b, u = a - b, puts ax
      // within bx + da (vx +- sqrt(cut)) / dc: linear in da = az - bz, so over the z range of
      // plane p its ends are at the range's ends (2 um of slack for rounding).
      std::size_t tested = 0;
      for (int q = 0; q < passing; ++q) {
        const std::int32_t j = jBegin + ws.passingB[q];
        const float bx = f.x[j], bz = f.z[j];
        const float dc = cz - bz, vx = cx - bx;
        const float inv = 1.f / dc, lo = (f.zMin[plane] - bz) * inv, hi = (f.zMax[plane] - bz) * inv;
        const float e0 = lo * (vx - reachX), e1 = lo * (vx + reachX), e2 = hi * (vx - reachX), e3 = hi * (vx + reachX);
        const auto [iBegin, iEnd] = f.xRange(plane, bx + std::min(std::min(e0, e1), std::min(e2, e3)) - 2e-3f,
                                             bx + std::max(std::max(e0, e1), std::max(e2, e3)) + 2e-3f);
        ws.pairB[q] = j;
        ws.aBegin[q] = iBegin;
        ws.aEnd[q] = iEnd;
        tested += std::size_t(iEnd - iBegin);
      }
      if (ws.passingA.size() < tested + kSlack) {
        ws.passingA.resize(tested + kSlack);
        ws.passingPairB.resize(tested + kSlack);
        ws.passingScatter.resize(tested + kSlack);
      }
      const int near = kernels.linesPassingNearEach(f.x.data(), f.y.data(), f.z.data(), ws.pairB.data(), ws.aBegin.data(), ws.aEnd.data(),
                                                    passing, cx, cy, cz, maxSlope, cut, ws.passingPairB.data(), ws.passingA.data(),
                                                    ws.passingScatter.data());
      for (int q = 0; q < near; ++q) {
        const std::int32_t triplet[3] = {f.hit[ws.passingA[q]], f.hit[ws.passingPairB[q]], c};
        if (timed && !timesAgree(hits, triplet, params.timeWindow)) continue;
        ws.triplets.push_back({ws.passingScatter[q], {triplet[0], triplet[1], triplet[2]}});
      }
    }
  }
  sortBestFirst(ws.triplets);
  int added = 0;
  for (const auto& t : ws.triplets) {
    if (!available[t.hits[0]] || !available[t.hits[1]]) continue;
    available[t.hits[0]] = available[t.hits[1]] = 0;
    tracks.hits.insert(tracks.hits.end(), t.hits, t.hits + 3);
    tracks.offset.push_back(static_cast<std::uint32_t>(tracks.hits.size()));
    tracks.scatter.push_back(t.scatter);
    ++added;
  }
  return added;
}

}  // namespace velobench
