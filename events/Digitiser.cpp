#include "events/Digitiser.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "events/SuperPixel.h"
#include "events/SuperPixelMasks.h"

namespace velobench {

namespace {

using Shape = Digitiser::Shape;

Shape normalised(Shape s) {
  int minC = s[0][0], minR = s[0][1];
  for (auto& p : s) {
    minC = std::min(minC, p[0]);
    minR = std::min(minR, p[1]);
  }
  for (auto& p : s) {
    p[0] -= minC;
    p[1] -= minR;
  }
  std::sort(s.begin(), s.end());
  return s;
}

// All fixed shapes of up to maxN pixels that are 4-connected, plus the 8-connected (diagonal)
// ones up to diagonalN pixels; real VELO clusters are 8-connected but rarely diagonal.
std::vector<std::set<Shape>> enumerateShapes(int maxN, int diagonalN) {
  std::vector<std::set<Shape>> bySize(maxN + 1);
  bySize[1].insert(Shape{{0, 0}});
  for (int n = 1; n < maxN; ++n) {
    const bool diagonal = n + 1 <= diagonalN;
    for (const auto& s : bySize[n]) {
      std::set<std::array<int, 2>> cells(s.begin(), s.end());
      for (const auto& p : s)
        for (int dc = -1; dc <= 1; ++dc)
          for (int dr = -1; dr <= 1; ++dr) {
            if ((dc == 0 && dr == 0) || (!diagonal && dc != 0 && dr != 0)) continue;
            const std::array<int, 2> q{p[0] + dc, p[1] + dr};
            if (cells.count(q)) continue;
            Shape grown = s;
            grown.push_back(q);
            bySize[n + 1].insert(normalised(std::move(grown)));
          }
    }
  }
  return bySize;
}

int mod(int v, int n) { return ((v % n) + n) % n; }

// True when some pixels of the shape touch the rest only through a corner.
bool needsDiagonal(const Shape& s) {
  std::set<std::array<int, 2>> cells(s.begin(), s.end());
  std::set<std::array<int, 2>> reached{s[0]};
  std::vector<std::array<int, 2>> todo{s[0]};
  while (!todo.empty()) {
    const auto p = todo.back();
    todo.pop_back();
    for (const auto& d : {std::array<int, 2>{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const std::array<int, 2> q{p[0] + d[0], p[1] + d[1]};
      if (cells.count(q) && reached.insert(q).second) todo.push_back(q);
    }
  }
  return reached.size() != cells.size();
}

}  // namespace

Digitiser::Digitiser(const VeloGeometry& geometry, DigitiserOptions options)
    : m_geometry(geometry), m_options(options) {
  const int maxN = std::max(1, options.maxPixelsPerCluster);
  const auto shapes = enumerateShapes(maxN, std::min(maxN, 4));
  m_shapes.assign(maxN + 1, {});
  for (int n = 1; n <= maxN; ++n) {
    m_shapes[n].assign(n * n, -1);
    std::vector<std::array<int, 4>> bestKey(n * n, {1, 1 << 30, 0, 0});
    for (const auto& s : shapes[n]) {
      int sc = 0, sr = 0, w = 0, h = 0;
      for (auto& p : s) {
        sc += p[0];
        sr += p[1];
        w = std::max(w, p[0] + 1);
        h = std::max(h, p[1] + 1);
      }
      // Edge-connected first, then most compact: smallest bounding box, then the squarest, then
      // taller (real VELO clusters spread more along rows of 55 um than across the wider
      // chip-border columns).
      const std::array<int, 4> key{needsDiagonal(s) ? 1 : 0, w * h, std::abs(w - h), w};
      const int slot = mod(sc, n) * n + mod(sr, n);
      if (key < bestKey[slot]) {
        bestKey[slot] = key;
        if (m_shapes[n][slot] < 0) {
          m_shapes[n][slot] = static_cast<int>(m_shapeStore.size());
          m_shapeStore.push_back(s);
        } else {
          m_shapeStore[m_shapes[n][slot]] = s;
        }
      }
    }
  }
  for (const auto& shape : m_shapeStore) m_shapeNeedsDiagonal.push_back(needsDiagonal(shape));
}

int Digitiser::shapeIndex(int n, int a, int b) const {
  if (n < 1 || n >= static_cast<int>(m_shapes.size())) return -1;
  return m_shapes[n][mod(a, n) * n + mod(b, n)];
}

const Digitiser::Shape* Digitiser::shapeFor(int n, int a, int b) const {
  const int idx = shapeIndex(n, a, b);
  return idx < 0 ? nullptr : &m_shapeStore[idx];
}

float Digitiser::shapeWeight(int n, int index) const {
  const std::size_t bin = std::min<std::size_t>(std::size_t(n), m_options.sizeFrequency.size()) - 1;
  const float diagonal = m_options.diagonalFraction[bin];
  return m_options.sizeFrequency[bin] * (m_shapeNeedsDiagonal[index] ? diagonal : 1.f - diagonal);
}

int Digitiser::findSensor(int module, Point3 g) const {
  int best = -1;
  float bestDz = 0.05f;  // mm: clusters lie in their sensor plane
  for (int k = 0; k < kSensorsPerModule; ++k) {
    const int s = firstSensorOfModule(module) + k;
    const Point3 l = m_geometry.globalToLocal(s, g);
    const float xMin = m_geometry.columnLocalX(0) - 0.5f * m_geometry.columnPitch(0);
    const float xMax = m_geometry.columnLocalX(kSensorColumns - 1) + 0.5f * m_geometry.columnPitch(kSensorColumns - 1);
    if (l.x < xMin || l.x > xMax || l.y < 0.f || l.y > kSensorRows * kPixelSize) continue;
    if (std::abs(l.z) < bestDz) {
      bestDz = std::abs(l.z);
      best = s;
    }
  }
  return best;
}

void Digitiser::digitise(Event& ev, DigitiserStats* stats) const {
  const auto& c = ev.truth.clusters;
  // pixel channel -> MC cluster; std::map keeps channels sorted for the links and the SPs.
  std::map<std::uint32_t, std::uint32_t> pixelOwner;
  DigitiserStats local;
  for (int m = 0; m < kNumModules; ++m) {
    for (std::uint32_t i = c.modulePrefix[m]; i < c.modulePrefix[m + 1]; ++i) {
      ++local.clusters;
      const Point3 g{c.x[i], c.y[i], c.z[i]};
      const int s = findSensor(m, g);
      if (s < 0) {
        if (local.outsideSensors++ == 0) local.firstOutside = i;
        continue;
      }
      const Point3 l = m_geometry.globalToLocal(s, g);
      const float meanCol = m_geometry.columnOfLocalX(l.x);
      const float meanRow = VeloGeometry::rowOfLocalY(l.y);
      // The most likely pixel count whose 1/n centroid grid gives the position back; when none
      // does, the one that comes closest.
      int bestN = 1, bestSc = 0, bestSr = 0;
      float bestErr = 1e30f, bestWeight = 0.f;
      for (int n = 1; n < static_cast<int>(m_shapes.size()); ++n) {
        const int sc = static_cast<int>(std::lround(meanCol * n));
        const int sr = static_cast<int>(std::lround(meanRow * n));
        const int candidate = shapeIndex(n, sc, sr);
        if (candidate < 0) continue;
        const float ex = m_geometry.localXOfColumn(static_cast<float>(sc) / n) - l.x;
        const float ey = VeloGeometry::localYOfRow(static_cast<float>(sr) / n) - l.y;
        const float err = std::hypot(ex, ey);
        const float weight = err <= m_options.positionToleranceMm ? shapeWeight(n, candidate) : 0.f;
        if (weight > bestWeight || (bestWeight == 0.f && weight == 0.f && err < bestErr - 1e-6f)) {
          bestWeight = weight;
          bestErr = err;
          bestN = n;
          bestSc = sc;
          bestSr = sr;
        }
      }
      const Shape& shape = *shapeFor(bestN, bestSc, bestSr);
      int sumC = 0, sumR = 0;
      for (auto& p : shape) {
        sumC += p[0];
        sumR += p[1];
      }
      const int dc = (bestSc - sumC) / bestN, dr = (bestSr - sumR) / bestN;
      for (auto& p : shape) {
        const int col = std::clamp(p[0] + dc, 0, kSensorColumns - 1);
        const int row = std::clamp(p[1] + dr, 0, kSensorRows - 1);
        const auto id = channelId(s, col, row);
        if (!pixelOwner.emplace(id, i).second) ++local.pixelCollisions;
      }
    }
  }

  SuperPixelMasks sps;
  // Each pixel carries its MC cluster's time where the sample has times.
  const bool timed = !c.t.empty();
  for (const auto& [id, owner] : pixelOwner) {
    if (timed) sps.addPixel(channelSensor(id), channelColumn(id), channelRow(id), c.t[owner]);
    else sps.addPixel(channelSensor(id), channelColumn(id), channelRow(id));
  }
  local.superPixels = sps.size();
  ev.banks = sps.toBanks(&local.isolatedSuperPixels);
  ev.truth.pixelLinks.clear();
  ev.truth.pixelLinks.reserve(pixelOwner.size());
  for (const auto& [id, owner] : pixelOwner) ev.truth.pixelLinks.push_back({id, owner});
  local.pixels = pixelOwner.size();
  if (stats) {
    stats->clusters += local.clusters;
    stats->outsideSensors += local.outsideSensors;
    stats->firstOutside = local.firstOutside;
    stats->pixels += local.pixels;
    stats->pixelCollisions += local.pixelCollisions;
    stats->superPixels += local.superPixels;
    stats->isolatedSuperPixels += local.isolatedSuperPixels;
  }
}

}  // namespace velobench
