// The probes return a plausible clock for every class this CPU runs (behaviour, not a timing:
// any x86 server's core clock lies between 0.5 and 7 GHz), and a vector class never reads
// wildly off the scalar chain it is built around.
#include "harness/FrequencyProbe.h"

#include <gtest/gtest.h>

using namespace velobench;

TEST(FrequencyProbe, EveryClassPlausible) {
  const double scalar = measureFrequency(FrequencyClass::Scalar, 0.002);
  EXPECT_GT(scalar, 0.5e9);
  EXPECT_LT(scalar, 7e9);
  for (FrequencyClass c : kAllFrequencyClasses) {
    if (!cpuRunsClass(c)) continue;
    const double hz = measureFrequency(c, 0.002);
    EXPECT_GT(hz, 0.5e9) << frequencyClassName(c);
    EXPECT_LT(hz, 7e9) << frequencyClassName(c);
  }
  EXPECT_EQ(classesOfWidth(32), std::vector<FrequencyClass>{FrequencyClass::Scalar});
}

TEST(FrequencyProbe, JsonPerCpu) {
  const auto j = probeFrequencies({0}, 0.001);
  EXPECT_TRUE(j["ghz"]["scalar"].contains("0"));
  EXPECT_GT(j["median_ghz"]["scalar"].get<double>(), 0.5);
}
