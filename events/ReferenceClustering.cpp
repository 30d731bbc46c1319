#include "events/ReferenceClustering.h"

#include <algorithm>

#include "events/SuperPixel.h"

namespace velobench {

std::vector<std::uint32_t> decodeSensorPixels(int sensor, std::span<const std::uint32_t> bank) {
  std::vector<std::uint32_t> pixels;
  if (bank.empty()) return pixels;
  const std::size_t count = std::min<std::size_t>(bank[0], bank.size() - 1);
  for (std::size_t k = 1; k <= count; ++k) {
    const std::uint32_t w = bank[k];
    if (!spReservedBitsClear(w) || spColumn(w) >= kSpColumns) continue;
    for (int bit = 0; bit < 8; ++bit) {
      if (!(spMask(w) >> bit & 1)) continue;
      pixels.push_back(channelId(sensor, 2 * spColumn(w) + pixelColumnInSp(bit), 4 * spRow(w) + pixelRowInSp(bit)));
    }
  }
  std::sort(pixels.begin(), pixels.end());
  pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());
  return pixels;
}

std::vector<ReferenceCluster> referenceClusters(const RawBanks& banks, const VeloGeometry& geometry,
                                                ReferenceClusteringOptions options) {
  std::vector<ReferenceCluster> out;
  std::vector<std::uint32_t> stack, members;
  for (int s = 0; s < kNumSensors; ++s) {
    const auto pixels = decodeSensorPixels(s, banks.bank(s));
    std::vector<char> done(pixels.size(), 0);
    auto find = [&](int col, int row) -> long {
      if (col < 0 || col >= kSensorColumns || row < 0 || row >= kSensorRows) return -1;
      const auto id = channelId(s, col, row);
      auto it = std::lower_bound(pixels.begin(), pixels.end(), id);
      return (it != pixels.end() && *it == id) ? long(it - pixels.begin()) : -1;
    };
    for (std::size_t seed = 0; seed < pixels.size(); ++seed) {
      if (done[seed]) continue;
      done[seed] = 1;
      stack.assign(1, static_cast<std::uint32_t>(seed));
      members.clear();
      while (!stack.empty()) {
        const auto i = stack.back();
        stack.pop_back();
        members.push_back(pixels[i]);
        const int c = channelColumn(pixels[i]), r = channelRow(pixels[i]);
        for (int dc = -1; dc <= 1; ++dc)
          for (int dr = -1; dr <= 1; ++dr) {
            const long j = find(c + dc, r + dr);
            if (j >= 0 && !done[j]) {
              done[j] = 1;
              stack.push_back(static_cast<std::uint32_t>(j));
            }
          }
      }
      double sumCol = 0, sumRow = 0;
      for (auto id : members) {
        sumCol += channelColumn(id);
        sumRow += channelRow(id);
      }
      const float n = static_cast<float>(members.size());
      const float lx = geometry.localXOfColumn(static_cast<float>(sumCol / n));
      const float ly = VeloGeometry::localYOfRow(static_cast<float>(sumRow / n));
      const Point3 g = geometry.localToGlobal(s, lx, ly);
      ReferenceCluster rc{s, g.x, g.y, g.z, *std::min_element(members.begin(), members.end()),
                          static_cast<std::uint32_t>(members.size()), {}};
      if (options.keepPixels) {
        std::sort(members.begin(), members.end());
        rc.pixels = members;
      }
      out.push_back(std::move(rc));
    }
  }
  return out;
}

}  // namespace velobench
