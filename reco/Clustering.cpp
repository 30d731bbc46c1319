#include "reco/Clustering.h"

#include <algorithm>
#include <limits>

#include "events/SuperPixel.h"
#include "kernels/SpTables.h"

namespace velobench {

namespace {
std::int32_t findRoot(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}  // namespace

void clusterSensor(int sensor, std::span<const std::uint32_t> bank, std::uint8_t version, const VeloGeometry& geometry,
                   ClusteringWorkspace& ws, EventHits& hits, BankErrors& errors, std::span<const float> times) {
  if (bank.empty()) return;
  const bool timed = times.size() == bank.size();
  if (version != kVpBankVersion) {
    ++errors.unknownVersion;
    return;
  }
  const SpTables& t = spTables();
  std::size_t count = bank[0];
  if (count > bank.size() - 1) {
    ++errors.countPastEnd;
    count = bank.size() - 1;
  }
  if (ws.grid.size() != std::size_t(kSpColumns) * kSpRows) ws.grid.assign(std::size_t(kSpColumns) * kSpRows, -1);

  auto emit = [&](float sumCol, float sumRow, float n, std::uint32_t minChannel, float time) {
    const float lx = geometry.localXOfColumn(sumCol / n);
    const float ly = VeloGeometry::localYOfRow(sumRow / n);
    const Point3 g = geometry.localToGlobal(sensor, lx, ly);
    hits.push(g.x, g.y, g.z, static_cast<std::int32_t>(minChannel), moduleOfSensor(sensor));
    if (timed) hits.t.push_back(time);
  };
  auto minChannelOf = [&](int spCol, int spRow, std::uint8_t mask) {
    const int bit = __builtin_ctz(mask);
    return channelId(sensor, 2 * spCol + (bit >> 2), 4 * spRow + (bit & 3));
  };

  // Pass 1: validate words, resolve isolated SPs, register the others in the grid.
  ws.spWords.clear();
  ws.spTimes.clear();
  for (std::size_t k = 1; k <= count; ++k) {
    const std::uint32_t w = bank[k];
    if (!spReservedBitsClear(w) || spColumn(w) >= kSpColumns) {
      ++errors.outOfRange;
      continue;
    }
    if (spMask(w) == 0) {
      ++errors.emptySpWords;
      continue;
    }
    const std::size_t cell = std::size_t(spColumn(w)) * kSpRows + spRow(w);
    if (ws.grid[cell] != -1) {
      ++errors.duplicatedSps;
      continue;
    }
    ws.grid[cell] = -2;  // occupied; replaced by a sub-SP index below for non-isolated SPs
    ws.spWords.push_back(w);
    if (timed) ws.spTimes.push_back(times[k]);
  }
  ws.subMask.clear();
  ws.cellOfSub.clear();
  ws.subTime.clear();
  for (std::size_t k = 0; k < ws.spWords.size(); ++k) {
    const std::uint32_t w = ws.spWords[k];
    const float time = timed ? ws.spTimes[k] : 0.f;
    const int c = spColumn(w), r = spRow(w);
    const std::uint8_t mask = spMask(w);
    const SpPatternInfo& p = t.pattern[mask];
    if (spIsolated(w)) {
      for (int k = 0; k < p.components; ++k) {
        const SpMoments& m = t.moments[p.componentMask[k]];
        emit(float(2 * c * m.pixels + m.sumCol), float(4 * r * m.pixels + m.sumRow), float(m.pixels),
             minChannelOf(c, r, p.componentMask[k]), time);
      }
      continue;
    }
    const std::size_t cell = std::size_t(c) * kSpRows + r;
    ws.grid[cell] = static_cast<std::int32_t>(ws.subMask.size());
    for (int k = 0; k < p.components; ++k) {
      ws.subMask.push_back(p.componentMask[k]);
      ws.cellOfSub.push_back(static_cast<std::uint32_t>(cell));
      if (timed) ws.subTime.push_back(time);
    }
  }

  // Pass 2: union-find over the sub-SPs of the non-isolated SPs.
  const std::size_t nSub = ws.subMask.size();
  ws.parent.resize(nSub);
  for (std::size_t i = 0; i < nSub; ++i) ws.parent[i] = static_cast<std::int32_t>(i);
  for (std::size_t i = 0; i < nSub; ++i) {
    const std::uint32_t cell = ws.cellOfSub[i];
    const int c = int(cell / kSpRows), r = int(cell % kSpRows);
    // Only neighbours later in (column, row) order: each pair is tested once.
    for (int d = 4; d < 8; ++d) {
      const int nc = c + kSpNeighbours[d][0], nr = r + kSpNeighbours[d][1];
      if (nc >= kSpColumns || nr < 0 || nr >= kSpRows) continue;
      const std::int32_t first = ws.grid[std::size_t(nc) * kSpRows + nr];
      if (first < 0) continue;
      for (std::int32_t j = first; j < std::int32_t(nSub) && ws.cellOfSub[j] == std::uint32_t(nc * kSpRows + nr); ++j) {
        if (!spAdjacent(t, d, ws.subMask[i], ws.subMask[j])) continue;
        const auto a = findRoot(ws.parent, std::int32_t(i)), b = findRoot(ws.parent, j);
        if (a != b) ws.parent[std::max(a, b)] = std::min(a, b);
      }
    }
    // Same-SP components are never connected (that is what split them).
  }
  ws.sumCol.assign(nSub, 0);
  ws.sumRow.assign(nSub, 0);
  ws.count.assign(nSub, 0);
  ws.minChannel.assign(nSub, 0xFFFFFFFFu);
  if (timed) ws.minTime.assign(nSub, std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < nSub; ++i) {
    const auto root = findRoot(ws.parent, std::int32_t(i));
    const std::uint32_t cell = ws.cellOfSub[i];
    const int c = int(cell / kSpRows), r = int(cell % kSpRows);
    const SpMoments& m = t.moments[ws.subMask[i]];
    ws.sumCol[root] += std::uint32_t(2 * c * m.pixels + m.sumCol);
    ws.sumRow[root] += std::uint32_t(4 * r * m.pixels + m.sumRow);
    ws.count[root] += m.pixels;
    ws.minChannel[root] = std::min(ws.minChannel[root], minChannelOf(c, r, ws.subMask[i]));
    if (timed) ws.minTime[root] = std::min(ws.minTime[root], ws.subTime[i]);
  }
  for (std::size_t i = 0; i < nSub; ++i)
    if (ws.parent[i] == std::int32_t(i))
      emit(float(ws.sumCol[i]), float(ws.sumRow[i]), float(ws.count[i]), ws.minChannel[i], timed ? ws.minTime[i] : 0.f);

  // Leave the grid empty for the next sensor, touching only the cells used.
  for (const std::uint32_t w : ws.spWords) ws.grid[std::size_t(spColumn(w)) * kSpRows + spRow(w)] = -1;
}

ClusteringSummary clusterEvent(const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws, EventHits& hits) {
  ClusteringSummary s;
  hits.clear();
  for (int sensor = 0; sensor < kNumSensors; ++sensor) {
    const int plane = planeOfModule(moduleOfSensor(sensor));
    if (sensor % (2 * kSensorsPerModule) == 0) hits.planePrefix[plane] = static_cast<std::uint32_t>(hits.size());
    clusterSensor(sensor, banks.bank(sensor), banks.version[sensor], geometry, ws, hits, s.errors, banks.bankTimes(sensor));
  }
  hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(hits.size());
  hits.phi.resize(hits.size());
  s.clusters = hits.size();
  return s;
}

ClusteringSummary clusterEvent(const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws) {
  EventHits hits;
  return clusterEvent(banks, geometry, ws, hits);
}

}  // namespace velobench
