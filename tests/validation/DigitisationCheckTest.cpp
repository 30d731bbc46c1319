// The validation of the digitisation (validation/DigitisationCheck.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "validation/DigitisationCheck.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(DigitisationCheck, SeparatesAPerSensorOffsetOfTheInputFromTheRest) {
  DigitisationCheck check;
  // Sensor 5: every residual is the same affine offset (1 um in z, a tilt in x over the sensor)
  // plus a small alternating part that no affine map of (u, v) can absorb.
  for (int i = 0; i < 400; ++i) {
    const float u = 0.1f * float(i % 20), v = 0.7f * float(i / 20);
    const float wiggle = (i % 2 ? 0.2f : -0.2f);
    check.samples.push_back({5, u, v, {0.5f + 0.3f * u + wiggle, -0.4f, 1.0f}});
    check.residualsUm.push_back(0.f);
  }
  const auto offset = check.inputGridOffset();
  ASSERT_EQ(offset.residualsUm.size(), 400u);
  const auto left = summarise(offset.residualsUm);
  EXPECT_NEAR(left.max, 0.2, 0.05);  // the fit takes a little of the wiggle (it correlates with u)
  // The largest offset the map gives: at u = 1.9, x = 0.5 + 0.57, y = -0.4, z = 1.
  EXPECT_NEAR(offset.maxSensorOffsetUm, std::sqrt(1.07 * 1.07 + 0.16 + 1.0), 0.03);
}
