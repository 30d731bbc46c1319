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

TEST(VelopixJson, RefusesNonFiniteAndOutOfRangeNumbers) {
  // Each bad value replaces one field of a valid event; every one is refused where it enters,
  // naming the file and the field (no NaN reaches the validator, no float-to-int overflow).
  std::string prefix;
  for (int i = 0; i < 50; ++i) prefix += "1,";
  const auto event = [&](const std::string& x, const std::string& pid, const std::string& eta, const std::string& last) {
    return R"({"module_prefix_sum":[0,1,)" + prefix + last + R"(],"x":[)" + x +
           R"(],"y":[2.0],"z":[-287.5],"montecarlo":{"description":["key","pid","p","pt","eta","phi","isLong","isDown","hasVelo","hasUT","hasScifi","fromBeautyDecay","fromCharmDecay","fromStrangeDecay","charge","hits"],"particles":[[7,)" +
           pid + ",1000.0,100.0," + eta + R"(,0.1,1,0,1,1,1,1,0,0,1.0,[0]]]}})";
  };
  EXPECT_NO_THROW(parseVelopixJson(event("1.0", "211", "3.0", "1"), "ok.json"));
  const auto refused = [&](const std::string& text, const char* field) {
    const std::string msg = errorOf([&] { parseVelopixJson(text, "bad.json"); });
    EXPECT_NE(msg.find("bad.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
  };
  refused(event("1.0", "211", "1e39", "1"), "eta");                 // beyond float: would be inf
  refused(event("1e400", "211", "3.0", "1"), "unreadable JSON");    // beyond double
  refused(event("1.0", "3e9", "3.0", "1"), "pid");                  // beyond int32
  refused(event("1.0", "-2147483648", "3.0", "1"), "pid");          // std::abs would overflow
  refused(event("1.0", "211.5", "3.0", "1"), "pid");                // not an integer
  refused(event("1.0", "211", "3.0", "1e30"), "module_prefix_sum"); // a float where an index goes
  // Just past 2^63 - 1 as a double (2^63): refused as out of range, not converted (fuzz finding).
  refused(event("1.0", "211", "3.0", "9223372036854775896.08"), "is not an integer in range");
  refused(event("1.0", "211", "3.0", "9223372036854775808.0"), "is not an integer in range");
  refused(event("1.0", "2147483648.0", "3.0", "1"), "is not an integer in range");  // 2^31 as a pid
  EXPECT_NO_THROW(parseVelopixJson(event("1.0", "211.0", "3.0", "1.0"), "integral.json"));  // integral floats are read
}

TEST(VelopixJson, ParticleLayoutComesFromTheDescription) {
  std::string prefix;
  for (int i = 0; i < 50; ++i) prefix += "1,";
  const auto event = [&](const std::string& montecarlo) {
    return R"({"module_prefix_sum":[0,1,)" + prefix + R"(1],"x":[1.0],"y":[2.0],"z":[-287.5],"montecarlo":)" + montecarlo + "}";
  };
  const std::string columns = R"(["key","pid","p","pt","eta","phi","isLong","isDown","hasVelo","hasUT","hasScifi","fromBeautyDecay","fromCharmDecay","fromStrangeDecay","charge","hits"])";
  const std::string row = R"([[7,211,1000.0,100.0,3.0,0.1,1,0,1,1,1,1,0,0,1.0,[0]]])";
  EXPECT_EQ(parseVelopixJson(event(R"({"description":)" + columns + R"(,"particles":)" + row + "}"), "u1.json").truth.particles[0].pid, 211);
  EXPECT_EQ(parseVelopixJson(event(R"({"description":["hits"],"particles":[[[0]]]})"), "u2.json").truth.particles[0].clusters.size(), 1u);
  // Missing: said as such, not as a malformed particle row.
  auto msg = errorOf([&] { parseVelopixJson(event(R"({"particles":[[[0]]]})"), "nodesc.json"); });
  EXPECT_NE(msg.find("nodesc.json: montecarlo.description is missing"), std::string::npos) << msg;
  // Sixteen columns in another order would swap p and pt silently: refused.
  std::string swapped = columns;
  swapped.replace(swapped.find("\"p\",\"pt\""), 8, "\"pt\",\"p\"");
  msg = errorOf([&] { parseVelopixJson(event(R"({"description":)" + swapped + R"(,"particles":)" + row + "}"), "order.json"); });
  EXPECT_NE(msg.find("is neither the 16 Upgrade 1 columns"), std::string::npos) << msg;
}
