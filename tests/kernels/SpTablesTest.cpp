// The super-pixel lookup tables (kernels/SpTables.h) against a brute-force pixel clustering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "events/Geometry.h"
#include "events/RawBanks.h"
#include "events/SuperPixel.h"
#include "events/ReferenceClustering.h"
#include "kernels/SpTables.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(SpTables, AgreeWithBruteForcePixelClusteringForEveryPattern) {
  const auto& t = spTables();
  const VeloGeometry g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  for (int m = 1; m < 256; ++m) {
    RawBanks banks = makeRawBanks([&] {
      std::array<std::vector<std::uint32_t>, kNumSensors> w;
      w[5].push_back(encodeSuperPixel({std::uint8_t(m), 10, 20, true}));
      return w;
    }());
    const auto ref = referenceClusters(banks, g, {.keepPixels = true});
    ASSERT_EQ(int(ref.size()), t.pattern[m].components) << "mask " << m;
    ASSERT_EQ(t.moments[m].pixels, __builtin_popcount(m));
    // The least channel of the pattern's pixels, and of each component's as the reference finds it.
    int leastChannel = 1 << 16;
    for (int bit = 0; bit < 8; ++bit)
      if (m >> bit & 1) leastChannel = std::min(leastChannel, (bit >> 2) << 8 | (bit & 3));
    ASSERT_EQ(t.moments[m].firstPixelChannel, leastChannel) << "mask " << m;
    std::vector<std::uint32_t> fromTable, fromReference;
    for (int j = 0; j < t.pattern[m].components; ++j)
      fromTable.push_back(channelId(5, 2 * 20, 4 * 10) | t.pattern[m].componentMoments[j].firstPixelChannel);
    for (const auto& r : ref) fromReference.push_back(r.channel);
    std::sort(fromTable.begin(), fromTable.end());
    std::sort(fromReference.begin(), fromReference.end());
    ASSERT_EQ(fromTable, fromReference) << "mask " << m;
    // Each component's moments, as the isolated SPs read them, from its own pixels.
    for (int j = 0; j < t.pattern[m].components; ++j) {
      const int c = t.pattern[m].componentMask[j];
      int sumCol = 0, sumRow = 0;
      for (int bit = 0; bit < 8; ++bit)
        if (c >> bit & 1) sumCol += bit >> 2, sumRow += bit & 3;
      const SpMoments& mo = t.pattern[m].componentMoments[j];
      ASSERT_EQ(mo.pixels, __builtin_popcount(c)) << "mask " << m << " component " << j;
      ASSERT_EQ(mo.sumCol, sumCol) << "mask " << m << " component " << j;
      ASSERT_EQ(mo.sumRow, sumRow) << "mask " << m << " component " << j;
      // The centroid as whole column, fraction and row: their sum is the pixels' mean.
      const SpCentroid& ce = t.pattern[m].componentCentroid[j];
      const double pixels = __builtin_popcount(c);
      ASSERT_LE(ce.column, 1) << "mask " << m << " component " << j;
      ASSERT_GE(ce.columnFraction, 0.f);
      ASSERT_LT(ce.columnFraction, 1.f);
      ASSERT_NEAR(ce.column + ce.columnFraction, sumCol / pixels, 1e-6) << "mask " << m << " component " << j;
      ASSERT_NEAR(ce.row, sumRow / pixels, 1e-6) << "mask " << m << " component " << j;
    }
  }
  // Adjacency: two SPs in each direction, every pair of single-pixel patterns.
  for (int d = 0; d < 8; ++d)
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) {
        const int dc = kSpNeighbours[d][0], dr = kSpNeighbours[d][1];
        const int ca = a >> 2, ra = a & 3, cb = 2 * dc + (b >> 2), rb = 4 * dr + (b & 3);
        const bool touch = std::abs(ca - cb) <= 1 && std::abs(ra - rb) <= 1;
        ASSERT_EQ(spAdjacent(t, d, std::uint8_t(1 << a), std::uint8_t(1 << b)), touch);
      }
}
