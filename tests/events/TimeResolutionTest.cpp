// events/TimeResolution.h: the errors are standard normal, reproducible and independent per event
// and SP; smearing leaves the count words and untimed events alone.
#include "events/TimeResolution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "events/EventFile.h"
#include "tests/TestData.h"

using namespace velobench;

TEST(TimeResolution, ErrorsAreStandardNormal) {
  // 200,000 draws: the mean's standard error is 0.0022 and the variance's 0.0032; bounds at
  // about 5 of them, and the fraction beyond 2 sigma against the normal's 4.55%.
  const int n = 200000;
  double sum = 0, sum2 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double e = timeErrorOf(7, static_cast<std::uint64_t>(i / 1000), static_cast<std::uint64_t>(i % 1000));
    ASSERT_TRUE(std::isfinite(e));
    sum += e;
    sum2 += e * e;
    beyond2 += std::abs(e) > 2.0;
  }
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.011);
  EXPECT_NEAR(variance, 1.0, 0.016);
  EXPECT_NEAR(double(beyond2) / n, 0.0455, 0.0025);
}

TEST(TimeResolution, ErrorsDependOnSeedEventAndIndexAlone) {
  EXPECT_EQ(timeErrorOf(1, 5, 9), timeErrorOf(1, 5, 9));
  EXPECT_NE(timeErrorOf(1, 5, 9), timeErrorOf(2, 5, 9));
  EXPECT_NE(timeErrorOf(1, 5, 9), timeErrorOf(1, 6, 9));
  EXPECT_NE(timeErrorOf(1, 5, 9), timeErrorOf(1, 5, 10));
  // Neighbouring SPs uncorrelated: the correlation of consecutive indices over 100,000 pairs
  // (standard error 0.0032).
  double sxy = 0, sxx = 0;
  for (std::uint64_t i = 0; i < 100000; ++i) {
    const double a = timeErrorOf(3, 0, 2 * i), b = timeErrorOf(3, 0, 2 * i + 1);
    sxy += a * b;
    sxx += a * a;
  }
  EXPECT_NEAR(sxy / sxx, 0.0, 0.016);
}

TEST(TimeResolution, SmearsTheSuperPixelTimesOnly) {
  Event ev;
  ev.number = 4;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ev.banks.spTime = {nan, 1.0f, 1.0f, nan, 2.0f};
  const Event original = ev;
  smearSuperPixelTimes(ev, {});  // sigma 0: as it was
  for (std::size_t i = 0; i < ev.banks.spTime.size(); ++i) EXPECT_EQ(std::isnan(ev.banks.spTime[i]), std::isnan(original.banks.spTime[i]));
  EXPECT_EQ(ev.banks.spTime[1], 1.0f);
  const TimeResolution r{0.05f, 11};
  smearSuperPixelTimes(ev, r);
  EXPECT_TRUE(std::isnan(ev.banks.spTime[0]) && std::isnan(ev.banks.spTime[3]));
  for (std::size_t i : {1u, 2u, 4u})
    EXPECT_NEAR(ev.banks.spTime[i], original.banks.spTime[i] + 0.05 * timeErrorOf(11, 4, i), 1e-6) << i;
  EXPECT_NE(ev.banks.spTime[1], ev.banks.spTime[2]);  // two SPs of one time, each its own error

  Event untimed;
  smearSuperPixelTimes(untimed, r);
  EXPECT_FALSE(untimed.banks.hasTimes());
}
