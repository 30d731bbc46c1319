// Counter resolution: every counter gets a source or a reason; the software events, which the
// kernel has even without a PMU, count.
#include "harness/Counters.h"

#include <gtest/gtest.h>

#include <chrono>
#include <ctime>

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

TEST(Counters, DescribedBySourceInTheOrderGiven) {
  const std::vector<CounterInfo> counters = {{"task-clock", CounterSource::PerfEvent, "software event"},
                                             {"cycles", CounterSource::Unavailable, "PAPI (...)"},
                                             {"PAPI_TOT_INS", CounterSource::Papi, "preset"},
                                             {"page-faults", CounterSource::PerfEvent, "software event"},
                                             {"llc-misses", CounterSource::Unavailable, "PAPI (...)"}};
  EXPECT_EQ(describeCounters(counters),
            "papi: PAPI_TOT_INS; perf_event: task-clock, page-faults; unavailable: cycles, llc-misses (velobench probe says why)");
  EXPECT_EQ(describeCounters({counters[0]}), "perf_event: task-clock");
  EXPECT_EQ(describeCounters({}), "none");
}

TEST(Counters, TaskClockCountsABusyThread) {
  const CounterPlan plan({"task-clock", "page-faults"});
  if (plan.counters()[0].source == CounterSource::Unavailable) GTEST_SKIP() << "no task-clock here: " << plan.counters()[0].detail;
  ThreadCounters counters(plan);
  counters.start();
  // Busy for 20 ms of this thread's own CPU time (the kernel's per-thread clock, independent of
  // perf_event), however loaded the machine is: task-clock must have counted about as much.
  const auto cpuNs = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return std::uint64_t(ts.tv_sec) * 1'000'000'000u + std::uint64_t(ts.tv_nsec);
  };
  const std::uint64_t c0 = cpuNs();
  volatile std::uint64_t x = 0;
  while (cpuNs() - c0 < 20'000'000u) x = x + 1;
  counters.stop();
  EXPECT_GT(counters.values()[0], 15'000'000u);  // ns
  EXPECT_LT(counters.values()[0], 2'000'000'000u);
  const auto j = countersJson(plan, counters.values(), 10);
  EXPECT_TRUE(j.contains("task-clock"));
  EXPECT_DOUBLE_EQ(j["per_event"]["task-clock"].get<double>(), double(counters.values()[0]) / 10);
}
