// The global event cut (reco/Gec.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "reco/Gec.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(Gec, DropsTheLargestFraction) {
  std::vector<std::uint64_t> sps(100);
  std::iota(sps.begin(), sps.end(), 1);
  const auto r = applyGec(sps, parseGec("0.07"));
  EXPECT_EQ(r.dropped, 7u);
  EXPECT_EQ(r.threshold, 93u);
  EXPECT_EQ(applyGec(sps, parseGec("off")).dropped, 0u);
  GecConfig abs;
  abs.mode = GecConfig::Mode::MaxSps;
  abs.maxSps = 50;
  EXPECT_EQ(applyGec(sps, abs).kept.size(), 50u);
  EXPECT_THROW(parseGec("1.5"), std::invalid_argument);
}
