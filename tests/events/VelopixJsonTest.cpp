// The velopix JSON import (events/VelopixJson.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "events/VelopixJson.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(VelopixJson, ImportsAndRefusesMalformed) {
  const std::string ok = R"({"module_prefix_sum":[0,1,)" + std::string([] {
    std::string s;
    for (int i = 0; i < 50; ++i) s += "1,";
    return s;
  }()) + R"(1],"x":[1.0],"y":[2.0],"z":[-287.5],"montecarlo":{"description":["key","pid","p","pt","eta","phi","isLong","isDown","hasVelo","hasUT","hasScifi","fromBeautyDecay","fromCharmDecay","fromStrangeDecay","charge","hits"],"particles":[[7,211,1000.0,100.0,3.0,0.1,1,0,1,1,1,1,0,0,1.0,[0]]]}})";
  const Event ev = parseVelopixJson(ok, "ok.json");
  ASSERT_EQ(ev.truth.clusters.size(), 1u);
  ASSERT_EQ(ev.truth.particles.size(), 1u);
  const auto& p = ev.truth.particles[0];
  EXPECT_EQ(p.pid, 211);
  EXPECT_TRUE(p.has(kIsLong));
  EXPECT_TRUE(p.has(kFromBeauty));
  EXPECT_FALSE(p.has(kFromCharm));
  EXPECT_NE(errorOf([] { parseVelopixJson("{\"x\": [1,", "broken.json"); }).find("broken.json: malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf([] { parseVelopixJson("{\"x\": []}", "nokey.json"); }).find("missing key 'module_prefix_sum'"), std::string::npos);
}
