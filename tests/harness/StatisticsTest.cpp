#include "harness/Statistics.h"

#include <gtest/gtest.h>

#include "harness/ProcessGroup.h"

using namespace velobench;

TEST(Statistics, Describe) {
  const Distribution d = describe({4, 1, 3, 2, 5});
  EXPECT_EQ(d.count, 5u);
  EXPECT_DOUBLE_EQ(d.median, 3);
  EXPECT_DOUBLE_EQ(d.min, 1);
  EXPECT_DOUBLE_EQ(d.max, 5);
  EXPECT_DOUBLE_EQ(d.mean, 3);
  EXPECT_NEAR(d.cv, std::sqrt(2.5) / 3, 1e-12);  // sample standard deviation
  EXPECT_DOUBLE_EQ(d.p10, 1.4);
  EXPECT_DOUBLE_EQ(describe({7}).cv, 0);
  EXPECT_EQ(describe({}).count, 0u);
}

TEST(Statistics, Middle80) {
  std::vector<std::uint64_t> done;
  for (std::uint64_t i = 0; i < 100; ++i) done.push_back(1000 + 10 * (99 - i));  // any order
  const MiddleRate r = middle80Rate(done, 1000.0);
  // From the completion at index 10 to the one at index 89: 79 events completed in that window.
  EXPECT_EQ(r.events, 79u);
  EXPECT_DOUBLE_EQ(r.seconds, (89 - 10) * 10 / 1000.0);
}

TEST(ProcessGroup, CommonWindow) {
  // Process a completes at 0..99, b at 50..149 (ticks); windows [10, 89] and [60, 139]:
  // the common one is [60, 89]; a has 29 completions in (60, 89], b 29 too.
  std::vector<std::uint64_t> a, b;
  for (std::uint64_t i = 0; i < 100; ++i) a.push_back(i), b.push_back(50 + i);
  const CombinedRate r = combineOverCommonWindow({a, b}, 10.0);
  EXPECT_EQ(r.events, 58u);
  EXPECT_DOUBLE_EQ(r.seconds, 2.9);
  EXPECT_DOUBLE_EQ(r.eventsPerSecond, 58 / 2.9);
  EXPECT_EQ(combineOverCommonWindow({a, {200, 300}}, 10.0).events, 0u);  // no overlap: nothing
}
