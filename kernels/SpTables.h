#pragma once
// Super-pixel lookup tables for the sparse clustering (paper section 2.1). All of them derive
// from one definition, 8-connectivity of the pixels of a 2 x 4 SP (bit i: column i >> 2,
// row i & 3), and are generated at start-up; tests compare them pattern by pattern with a
// brute-force pixel clustering.
#include <array>
#include <cstdint>

namespace velobench {

struct SpMoments {
  std::uint8_t pixels;   // number of pixels
  std::uint8_t sumCol;   // sum of column offsets (0..1) over pixels
  std::uint8_t sumRow;   // sum of row offsets (0..3) over pixels
  // The first pixel (least column, then least row) as the low bits of a channel id: column offset
  // << 8 | row offset. Or'ed with the channel of the SP's pixel (0, 0), the component's channel.
  std::uint16_t firstPixelChannel;
};

// A component's mean pixel position within its SP, split as the geometry's column tables want
// it (column + fraction), so that an isolated SP's cluster needs no division.
struct SpCentroid {
  std::uint8_t column;   // whole part of the mean column offset: 0 or 1
  float columnFraction;  // the rest, in [0, 1)
  float row;             // mean row offset, 0..3
};

struct SpPatternInfo {
  std::uint8_t components;      // 0 (empty), 1 or 2 connected components
  std::array<std::uint8_t, 2> componentMask;  // the pixels of each component
  std::array<SpMoments, 2> componentMoments;  // moments[componentMask[j]]
  std::array<SpCentroid, 2> componentCentroid;  // from componentMoments[j]
};

// Directions to a neighbouring SP: (dCol, dRow) in {-1,0,1}^2 without (0,0), index 0..7.
inline constexpr std::array<std::array<int, 2>, 8> kSpNeighbours = {
    {{-1, -1}, {-1, 0}, {-1, 1}, {0, -1}, {0, 1}, {1, -1}, {1, 0}, {1, 1}}};

struct SpTables {
  std::array<SpPatternInfo, 256> pattern;  // split of a SP into its components
  std::array<SpMoments, 256> moments;      // pixel count and first moments
  // adjacentPixels[d][m]: the pixels of the SP in direction d that touch a pixel of m.
  // Two SPs are connected when (adjacentPixels[d][maskA] & maskB) != 0.
  std::array<std::array<std::uint8_t, 256>, 8> adjacentPixels;
};

const SpTables& spTables();  // built once, on first use

inline bool spAdjacent(const SpTables& t, int direction, std::uint8_t maskA, std::uint8_t maskB) {
  return (t.adjacentPixels[direction][maskA] & maskB) != 0;
}

}  // namespace velobench
