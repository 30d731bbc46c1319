// Super-pixel words (events/SuperPixel.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "events/SuperPixel.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(SuperPixel, EncodeDecodeAsDocumented) {
  const std::uint32_t w = encodeSuperPixel({0xA5, 63, 383, true});
  EXPECT_EQ(w, 0xA5u | (63u << 8) | (383u << 14) | (1u << 31));
  const SuperPixel sp = decodeSuperPixel(w);
  EXPECT_EQ(sp.mask, 0xA5);
  EXPECT_EQ(sp.row, 63);
  EXPECT_EQ(sp.column, 383);
  EXPECT_TRUE(sp.isolated);
  // Pixel bit 5: column 2*c + 1, row 4*r + 1.
  EXPECT_EQ(pixelColumnInSp(5), 1);
  EXPECT_EQ(pixelRowInSp(5), 1);
  const auto id = channelId(201, 700, 255);
  EXPECT_EQ(channelSensor(id), 201);
  EXPECT_EQ(channelColumn(id), 700);
  EXPECT_EQ(channelRow(id), 255);
  // LHCb's VPChannelID fields: column 700 is chip 2 (bits 16-17), column 188 within it (bits 8-15).
  EXPECT_EQ(id, 255u | (188u << 8) | (2u << 16) | (201u << 18));
}
