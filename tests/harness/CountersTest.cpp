// Counter resolution: every counter gets a source or a reason; the software events, which the
// kernel has even without a PMU, count.
#include "harness/Counters.h"

#include <gtest/gtest.h>

#include <chrono>

using namespace velobench;

TEST(Counters, EveryCounterHasASourceOrAReason) {
  const CounterPlan plan(defaultCounterNames());
  ASSERT_EQ(plan.counters().size(), defaultCounterNames().size());
  for (const auto& c : plan.counters()) EXPECT_FALSE(c.detail.empty()) << c.name;
  EXPECT_FALSE(plan.papiStatus().empty());
  const CounterPlan unknown({"no-such-counter"});
  EXPECT_EQ(unknown.counters()[0].source, CounterSource::Unavailable);
  EXPECT_NE(unknown.counters()[0].detail.find("PAPI"), std::string::npos);
}

TEST(Counters, TaskClockCountsABusyThread) {
  const CounterPlan plan({"task-clock", "page-faults"});
  if (plan.counters()[0].source == CounterSource::Unavailable) GTEST_SKIP() << "no task-clock here: " << plan.counters()[0].detail;
  ThreadCounters counters(plan);
  counters.start();
  const auto t0 = std::chrono::steady_clock::now();
  volatile std::uint64_t x = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(20)) x = x + 1;
  counters.stop();
  EXPECT_GT(counters.values()[0], 10'000'000u);  // ns: most of the 20 ms spent on the CPU
  EXPECT_LT(counters.values()[0], 2'000'000'000u);
  const auto j = countersJson(plan, counters.values(), 10);
  EXPECT_TRUE(j.contains("task-clock"));
  EXPECT_DOUBLE_EQ(j["per_event"]["task-clock"].get<double>(), double(counters.values()[0]) / 10);
}
