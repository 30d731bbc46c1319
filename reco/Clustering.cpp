#include "reco/Clustering.h"

#include <algorithm>
#include <array>
#include <limits>

#include "events/SuperPixel.h"
#include "kernels/KernelSet.h"
#include "kernels/PaddedArray.h"
#include "kernels/SpTables.h"

namespace velobench {

void ClusterStage::ensure(std::size_t capacity) {
  if (x.size() >= capacity) return;
  const std::size_t grown = std::max(capacity, 2 * x.size());
  for (auto* v : {&x, &y, &z, &t}) v->resize(grown);
  id.resize(grown);
  module.resize(grown);
}

void ClusterStage::appendTo(EventHits& hits, bool timed) const {
  hits.x.insert(hits.x.end(), x.begin(), x.begin() + n);
  hits.y.insert(hits.y.end(), y.begin(), y.begin() + n);
  hits.z.insert(hits.z.end(), z.begin(), z.begin() + n);
  hits.id.insert(hits.id.end(), id.begin(), id.begin() + n);
  hits.module.insert(hits.module.end(), module.begin(), module.begin() + n);
  if (timed) hits.t.insert(hits.t.end(), t.begin(), t.begin() + n);
}

namespace {
static_assert(kSpRows == 64, "a column of SPs is one 64-bit word");
constexpr std::uint32_t gridCell(int column, int row) { return std::uint32_t(column * kSpRows + row); }
constexpr int columnOfCell(std::uint32_t cell) { return int(cell / kSpRows); }
constexpr int rowOfCell(std::uint32_t cell) { return int(cell % kSpRows); }

// The linked SPs among the neighbours later in (column, row) order, as bits 0..3 for the
// directions 4..7 of kSpNeighbours: (0, +1), (+1, -1), (+1, 0), (+1, +1). Each pair is tested once.
inline unsigned laterLinkedNeighbours(const std::uint64_t* linked, int c, int r) {
  const unsigned above = unsigned((linked[c] >> r) >> 1) & 1u;  // row r + 1; none past row 63
  const std::uint64_t next = linked[c + 1];                   // column 384 is the empty border
  const unsigned right = unsigned(r > 0 ? next >> (r - 1) : next << 1) & 7u;  // rows r - 1 .. r + 1
  return above | right << 1;
}

// Room in the workspace for banks of up to `words` SP words in all, and for two clusters each on
// the stage: sized once per event, not per bank.
void reserveFor(ClusteringWorkspace& ws, std::size_t words) {
  if (ws.grid.size() != std::size_t(kSpColumns) * kSpRows) {
    ws.grid.assign(std::size_t(kSpColumns) * kSpRows, -1);
    ws.occupied.assign(kSpColumns + 1, 0);
    ws.linked.assign(kSpColumns + 1, 0);
  }
  // Written by index: every SP of a bank, at most two components each.
  if (ws.usedColumns.size() < words) {
    ws.usedColumns.resize(words);
    ws.isolatedAt.resize(words + kSlack);  // compress-stored whole vectors
    ws.linkedAt.resize(words + kSlack);
  }
  if (ws.subs.size() < 2 * words) {
    ws.subs.resize(2 * words);
    ws.parent.resize(2 * words);
    ws.sums.resize(2 * words);
    ws.roots.resize(2 * words);
    ws.subTime.resize(2 * words);
  }
  ws.stage.ensure(ws.stage.n + 2 * words);
}

// One sensor's clusters onto the stage, the workspace reserved for the bank (reserveFor). Isolated
// SPs (flagged by the front end, about half of them) are resolved from the lookup tables; the
// others go to the grid and the union-find. Timed is a template argument so that the untimed
// banks of every Run 3 event carry no time branch in the loops. Where the bank's addresses
// strictly increase, the duplicate check is dropped and the isolated SPs are resolved in a loop of
// their own.
template <bool Timed>
void clusterSensorOnto(const KernelSet& kernels, const SpTables& t, int sensor, std::span<const std::uint32_t> bank, const VeloGeometry& geometry,
                       ClusteringWorkspace& ws, BankErrors& errors, std::span<const float> times) {
  std::size_t count = bank[0];
  if (count > bank.size() - 1) {
    ++errors.countPastEnd;
    count = bank.size() - 1;
  }
  ClusterStage& out = ws.stage;
  const std::uint8_t module = static_cast<std::uint8_t>(moduleOfSensor(sensor));
  std::int32_t* const grid = ws.grid.data();
  std::uint64_t* const occupied = ws.occupied.data();
  std::uint64_t* const linked = ws.linked.data();

  // Copies in locals: the stores of the module bytes may alias anything, and would have every
  // cluster reload the transform and the stage's pointers.
  const SensorTransform transform = geometry.sensor(sensor);
  float* const outX = out.x.data();
  float* const outY = out.y.data();
  float* const outZ = out.z.data();
  float* const outT = out.t.data();
  std::int32_t* const outId = out.id.data();
  std::uint8_t* const outModule = out.module.data();
  std::size_t nOut = out.n;
  auto place = [&](float localX, float localY, std::uint32_t minChannel, float time) {
    const Point3 g = transform.toGlobal(localX, localY);
    const std::size_t k = nOut++;
    outX[k] = g.x;
    outY[k] = g.y;
    outZ[k] = g.z;
    outId[k] = static_cast<std::int32_t>(minChannel);
    outModule[k] = module;
    if constexpr (Timed) outT[k] = time;
  };
  auto emit = [&](float sumCol, float sumRow, float n, std::uint32_t minChannel, float time) {
    place(geometry.localXOfColumn(sumCol / n), VeloGeometry::localYOfRow(sumRow / n), minChannel, time);
  };
  // The channel of an SP's pixel (0, 0): a component's least channel is it or'ed with the table's
  // offset of the component's first pixel.
  auto spChannel = [sensor](int spCol, int spRow) { return channelId(sensor, 2 * spCol, 4 * spRow); };

  // Pass 1: validate words, resolve isolated SPs, register the others in the grid.
  std::size_t used = 0, nSub = 0;
  // The checks of a word's fields; its mask, or 0 where the word is counted as an error.
  auto validMask = [&](std::uint32_t w) -> std::uint8_t {
    if (!spReservedBitsClear(w) || spColumn(w) >= kSpColumns) {
      ++errors.outOfRange;
      return 0;
    }
    const std::uint8_t mask = spMask(w);
    if (mask == 0) ++errors.emptySpWords;
    return mask;
  };
  auto placeIsolated = [&](int c, int r, const SpPatternInfo& p, float time) {
    // The centroid from the table: no division, and the column known before any arithmetic.
    auto placeComponent = [&](int j) {
      const SpCentroid& centroid = p.componentCentroid[j];
      place(geometry.localXOfColumn(2 * c + centroid.column, centroid.columnFraction),
            VeloGeometry::localYOfRow(float(4 * r) + centroid.row), spChannel(c, r) | p.componentMoments[j].firstPixelChannel, time);
    };
    placeComponent(0);  // a valid word's mask is not empty
    if (p.components > 1) [[unlikely]] placeComponent(1);
  };
  auto registerLinked = [&](int c, int r, const SpPatternInfo& p, float time) {
    const std::uint32_t cell = gridCell(c, r);
    linked[c] |= std::uint64_t(1) << r;
    grid[cell] = static_cast<std::int32_t>(nSub);
    for (int j = 0; j < p.components; ++j) {
      ws.subs[nSub] = {cell, p.componentMask[j]};
      ws.parent[nSub] = static_cast<std::int32_t>(nSub);
      if constexpr (Timed) ws.subTime[nSub] = time;
      ++nSub;
    }
  };
  // The words parted by the front end's isolated flag without a branch, each list in bank order,
  // and whether the addresses strictly increase, as the front end writes them (every bank of the
  // MDF events).
  std::int32_t* const isolatedAt = ws.isolatedAt.data();
  std::int32_t* const linkedAt = ws.linkedAt.data();
  bool increasing = true;
  const std::size_t nIsolated = std::size_t(kernels.partIsolatedSpWords(bank.data(), 1, int(count) + 1, isolatedAt, linkedAt, &increasing));
  const std::size_t nLinked = count - nIsolated;
  if (increasing) {
    // No SP can be a duplicate. Each list in a loop of its own: the isolated SPs' clusters come
    // out in the same order as in the one pass below.
    for (std::size_t i = 0; i < nIsolated; ++i) {
      const std::uint32_t w = bank[isolatedAt[i]];
      const std::uint8_t mask = validMask(w);
      if (mask == 0) continue;
      placeIsolated(spColumn(w), spRow(w), t.pattern[mask], Timed ? times[isolatedAt[i]] : 0.f);
    }
    for (std::size_t i = 0; i < nLinked; ++i) {
      const std::uint32_t w = bank[linkedAt[i]];
      const std::uint8_t mask = validMask(w);
      if (mask == 0) continue;
      ws.usedColumns[used++] = std::uint32_t(spColumn(w));
      registerLinked(spColumn(w), spRow(w), t.pattern[mask], Timed ? times[linkedAt[i]] : 0.f);
    }
  } else {
    // Every SP is marked in `occupied`, for the duplicate check.
    for (std::size_t k = 1; k <= count; ++k) {
      const std::uint32_t w = bank[k];
      const std::uint8_t mask = validMask(w);
      if (mask == 0) continue;
      const int c = spColumn(w), r = spRow(w);
      const std::uint64_t bit = std::uint64_t(1) << r;
      if (occupied[c] & bit) {
        ++errors.duplicatedSps;
        continue;
      }
      occupied[c] |= bit;
      ws.usedColumns[used++] = std::uint32_t(c);
      const float time = Timed ? times[k] : 0.f;
      if (spIsolated(w)) placeIsolated(c, r, t.pattern[mask], time);
      else registerLinked(c, r, t.pattern[mask], time);
    }
  }

  // Pass 2: union-find over the sub-SPs of the non-isolated SPs. A union keeps the smaller index
  // as the root, so a cluster's root is its first sub-SP.
  const SubSp* const subs = ws.subs.data();
  std::int32_t* const parent = ws.parent.data();
  auto findRoot = [parent](std::int32_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  for (std::size_t i = 0; i < nSub; ++i) {
    const std::uint32_t cell = subs[i].cell;
    for (unsigned m = laterLinkedNeighbours(linked, columnOfCell(cell), rowOfCell(cell)); m != 0; m &= m - 1) {
      const int d = __builtin_ctz(m);
      const std::uint32_t next = cell + std::uint32_t(kSpNeighbours[4 + d][0] * kSpRows + kSpNeighbours[4 + d][1]);
      for (std::size_t j = std::size_t(grid[next]); j < nSub && subs[j].cell == next; ++j) {
        if (!spAdjacent(t, 4 + d, subs[i].mask, subs[j].mask)) continue;
        const auto a = findRoot(std::int32_t(i)), b = findRoot(std::int32_t(j));
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    // Same-SP components are never connected (that is what split them).
  }
  // Sums at the roots: a root comes before the rest of its cluster, so it starts the sums. A
  // parent never comes after its child, so in this order a sub-SP's parent already points at
  // the root: one read, no search. No branch on whether a sub-SP is a root (as random as the
  // clusters' sizes): a root's own sums replace what its slot held, the others add to their
  // root's, and the roots are listed for the emission. In the pipeline this took the MDF events'
  // preparation from 35.4 to 33.5 us an event, while a loop over the 10 events alone, which the
  // branch predictor learns by heart, ran the branches faster (9.8 against 10.0 ns per SP).
  ClusterSums* const sums = ws.sums.data();
  std::int32_t* const roots = ws.roots.data();
  std::size_t nRoots = 0;
  for (std::size_t i = 0; i < nSub; ++i) {
    const std::int32_t root = parent[parent[i]];
    parent[i] = root;
    const int c = columnOfCell(subs[i].cell), r = rowOfCell(subs[i].cell);
    const SpMoments& m = t.moments[subs[i].mask];
    const ClusterSums own{std::uint32_t(2 * c * m.pixels + m.sumCol), std::uint32_t(4 * r * m.pixels + m.sumRow), m.pixels,
                          spChannel(c, r) | m.firstPixelChannel, Timed ? ws.subTime[i] : 0.f};
    const bool isRoot = std::size_t(root) == i;
    const std::uint32_t keep = isRoot ? 0u : ~0u;
    ClusterSums& s = sums[root];
    s.sumCol = (s.sumCol & keep) + own.sumCol;
    s.sumRow = (s.sumRow & keep) + own.sumRow;
    s.pixels = (s.pixels & keep) + own.pixels;
    s.minChannel = std::min(s.minChannel | ~keep, own.minChannel);
    if constexpr (Timed) s.minTime = isRoot ? own.minTime : std::min(s.minTime, own.minTime);
    roots[nRoots] = static_cast<std::int32_t>(i);
    nRoots += isRoot;
  }
  for (std::size_t k = 0; k < nRoots; ++k) {
    const ClusterSums& s = sums[roots[k]];
    emit(float(s.sumCol), float(s.sumRow), float(s.pixels), s.minChannel, s.minTime);
  }
  out.n = nOut;

  // Leave the columns empty for the next sensor, touching only those used (the grid is read only
  // where a column's bit is set).
  for (std::size_t k = 0; k < used; ++k) occupied[ws.usedColumns[k]] = linked[ws.usedColumns[k]] = 0;
}

// Appends to the stage; false where the bank is skipped whole.
bool clusterSensorOnto(const KernelSet& kernels, const SpTables& t, int sensor, std::span<const std::uint32_t> bank, std::uint8_t version,
                       const VeloGeometry& geometry, ClusteringWorkspace& ws, BankErrors& errors, std::span<const float> times) {
  if (bank.empty()) return false;
  if (version != kVpBankVersion) {
    ++errors.unknownVersion;
    return false;
  }
  if (times.size() == bank.size()) clusterSensorOnto<true>(kernels, t, sensor, bank, geometry, ws, errors, times);
  else clusterSensorOnto<false>(kernels, t, sensor, bank, geometry, ws, errors, times);
  return true;
}
}  // namespace

void clusterSensor(const KernelSet& kernels, int sensor, std::span<const std::uint32_t> bank, std::uint8_t version, const VeloGeometry& geometry,
                   ClusteringWorkspace& ws, EventHits& hits, BankErrors& errors, std::span<const float> times) {
  ws.stage.n = 0;
  reserveFor(ws, bank.size());
  if (clusterSensorOnto(kernels, spTables(), sensor, bank, version, geometry, ws, errors, times)) ws.stage.appendTo(hits, times.size() == bank.size());
}

ClusteringSummary clusterEvent(const KernelSet& kernels, const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws, EventHits& hits) {
  ClusteringSummary s;
  hits.clear();
  ws.stage.n = 0;
  reserveFor(ws, banks.words.size());
  const SpTables& t = spTables();
  for (int sensor = 0; sensor < kNumSensors; ++sensor) {
    const int plane = planeOfModule(moduleOfSensor(sensor));
    if (sensor % (2 * kSensorsPerModule) == 0) hits.planePrefix[plane] = static_cast<std::uint32_t>(ws.stage.n);
    clusterSensorOnto(kernels, t, sensor, banks.bank(sensor), banks.version[sensor], geometry, ws, s.errors, banks.bankTimes(sensor));
  }
  hits.planePrefix[kNumPlanes] = static_cast<std::uint32_t>(ws.stage.n);
  ws.stage.appendTo(hits, banks.hasTimes());  // one time per word, or none, for every bank
  hits.phi.resize(hits.size());
  s.clusters = hits.size();
  return s;
}

ClusteringSummary clusterEvent(const KernelSet& kernels, const RawBanks& banks, const VeloGeometry& geometry, ClusteringWorkspace& ws) {
  EventHits hits;
  return clusterEvent(kernels, banks, geometry, ws, hits);
}

}  // namespace velobench
