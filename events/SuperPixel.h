#pragma once
// VELO-PIX super pixel (SP) words and LHCb channel ids.
// SP word: bits 0-7 pixel mask, 8-13 SP row (0..63), 14-22 SP column (0..383), bit 31 isolated.
// Pixel bit i of the mask is pixel (column 2*spCol + (i >> 2), row 4*spRow + (i & 3)).
#include <cstdint>

#include "events/Geometry.h"

namespace velobench {

inline constexpr int kSpRows = 64;
inline constexpr int kSpColumns = 384;

struct SuperPixel {
  std::uint8_t mask;
  std::uint8_t row;     // 0..63
  std::uint16_t column; // 0..383
  bool isolated;
};

inline constexpr std::uint32_t kSpIsolatedBit = 0x80000000u;  // set by the front end: no SP around is hit

constexpr std::uint32_t encodeSuperPixel(SuperPixel sp) {
  return std::uint32_t(sp.mask) | (std::uint32_t(sp.row & 0x3Fu) << 8) | (std::uint32_t(sp.column & 0x1FFu) << 14) |
         (sp.isolated ? kSpIsolatedBit : 0u);
}
constexpr std::uint8_t spMask(std::uint32_t w) { return std::uint8_t(w & 0xFFu); }
constexpr int spRow(std::uint32_t w) { return int((w >> 8) & 0x3Fu); }
constexpr int spColumn(std::uint32_t w) { return int((w >> 14) & 0x1FFu); }
constexpr bool spIsolated(std::uint32_t w) { return (w & kSpIsolatedBit) != 0; }
constexpr SuperPixel decodeSuperPixel(std::uint32_t w) {
  return {spMask(w), std::uint8_t(spRow(w)), std::uint16_t(spColumn(w)), spIsolated(w)};
}
// The SP's address, column above row (bits 8-22): ordered as the front end writes a bank, column by
// column and row by row within one.
inline constexpr std::uint32_t kSpAddressMask = 0x7FFF00u;
constexpr std::uint32_t spAddress(std::uint32_t w) { return w & kSpAddressMask; }
// Bits 23-30 must be zero in a well-formed word.
constexpr bool spReservedBitsClear(std::uint32_t w) { return (w & 0x7F800000u) == 0; }

constexpr int pixelColumnInSp(int bit) { return bit >> 2; }
constexpr int pixelRowInSp(int bit) { return bit & 3; }

// LHCb VPChannelID layout: row bits 0-7, column within chip 8-15, chip 16-17, sensor 18-25. The
// chip (column / 256) sits just above the column within it, so the sensor's column (0..767) is
// bits 8-17 whole: one shift, which the clustering does for every cluster.
static_assert(kSensorColumns <= 1024 && kSensorRows <= 256, "a column fills bits 8-17 of a channel id, a row bits 0-7");
constexpr std::uint32_t channelId(int sensor, int column, int row) {
  return std::uint32_t(row) | (std::uint32_t(column) << 8) | (std::uint32_t(sensor) << 18);
}
constexpr int channelSensor(std::uint32_t id) { return int(id >> 18); }
constexpr int channelColumn(std::uint32_t id) { return int(((id >> 16) & 3u) * 256 + ((id >> 8) & 0xFFu)); }
constexpr int channelRow(std::uint32_t id) { return int(id & 0xFFu); }

}  // namespace velobench
