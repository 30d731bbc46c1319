#include "kernels/SpTables.h"

#include <cstdlib>

namespace velobench {

namespace {
// Pixel positions in SP-relative units: the defining relation of every table.
int colOf(int bit) { return bit >> 2; }
int rowOf(int bit) { return bit & 3; }
bool touching(int c1, int r1, int c2, int r2) { return std::abs(c1 - c2) <= 1 && std::abs(r1 - r2) <= 1; }

SpTables build() {
  SpTables t{};
  for (int m = 0; m < 256; ++m) {
    // Components by flood fill over the (at most 8) pixels.
    std::uint8_t left = std::uint8_t(m);
    int k = 0;
    while (left) {
      std::uint8_t comp = std::uint8_t(left & -left), grown = 0;
      while (grown != comp) {
        grown = comp;
        for (int a = 0; a < 8; ++a) {
          if (!(comp >> a & 1)) continue;
          for (int b = 0; b < 8; ++b)
            if ((left >> b & 1) && touching(colOf(a), rowOf(a), colOf(b), rowOf(b))) comp |= std::uint8_t(1u << b);
        }
      }
      if (k < 2) t.pattern[m].componentMask[k] = comp;
      ++k;
      left = std::uint8_t(left & ~comp);
    }
    t.pattern[m].components = std::uint8_t(k);
    SpMoments mo{0, 0, 0, 0};
    for (int b = 0; b < 8; ++b)
      if (m >> b & 1) {
        if (mo.pixels == 0) mo.firstPixelChannel = std::uint16_t(colOf(b) << 8 | rowOf(b));
        ++mo.pixels;
        mo.sumCol = std::uint8_t(mo.sumCol + colOf(b));
        mo.sumRow = std::uint8_t(mo.sumRow + rowOf(b));
      }
    t.moments[m] = mo;
    for (int d = 0; d < 8; ++d) {
      const int dc = 2 * kSpNeighbours[d][0], dr = 4 * kSpNeighbours[d][1];
      std::uint8_t adj = 0;
      for (int a = 0; a < 8; ++a) {
        if (!(m >> a & 1)) continue;
        for (int b = 0; b < 8; ++b)
          if (touching(colOf(a), rowOf(a), colOf(b) + dc, rowOf(b) + dr)) adj |= std::uint8_t(1u << b);
      }
      t.adjacentPixels[d][m] = adj;
    }
  }
  for (auto& p : t.pattern)
    for (int j = 0; j < p.components && j < 2; ++j) {
      const SpMoments& mo = p.componentMoments[j] = t.moments[p.componentMask[j]];
      const int column = mo.sumCol / mo.pixels;  // 1 only when every pixel is in the second column
      p.componentCentroid[j] = {std::uint8_t(column), float(mo.sumCol - column * mo.pixels) / float(mo.pixels),
                                float(mo.sumRow) / float(mo.pixels)};
    }
  return t;
}
}  // namespace

const SpTables& spTables() {
  static const SpTables tables = build();
  return tables;
}

}  // namespace velobench
