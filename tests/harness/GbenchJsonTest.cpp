// The Google Benchmark form of a results file carries every field Google Benchmark's
// tools/compare.py reads (gbench/report.py, util.py): benchmarks[].name, run_type, real_time,
// cpu_time, time_unit, and for aggregates run_name, aggregate_name, aggregate_unit.
#include "harness/GbenchJson.h"

#include <gtest/gtest.h>

using namespace velobench;

TEST(GbenchJson, CellsAsRepetitionsAndAggregates) {
  nlohmann::json results = {{"schema", "velobench-results"}, {"schema_version", 1}, {"created", "2026-12-15T00:00:00Z"}};
  nlohmann::json reps = nlohmann::json::array();
  for (double r : {1000.0, 2000.0, 4000.0}) reps.push_back({{"events_per_s", r}, {"middle_events", 800}, {"events", 1000}});
  results["cells"] = {{{"id", "avx2/t1/N3/p1/buffered"}, {"status", "ok"}, {"config", {{"threads", 2}, {"processes", 1}}}, {"repetitions", reps}},
                      {{"id", "scalar/t1"}, {"status", "skipped"}, {"config", {{"threads", 1}, {"processes", 1}}}}};
  const auto gb = gbenchJson(results);
  ASSERT_TRUE(gb.contains("context"));
  const auto& b = gb["benchmarks"];
  ASSERT_EQ(b.size(), 3u + 4u);  // 3 repetitions, mean/median/stddev/cv; the skipped cell is absent
  for (const auto& e : b) {
    for (const char* key : {"name", "run_name", "run_type", "real_time", "cpu_time", "time_unit", "repetitions", "threads", "iterations"})
      EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_EQ(e["time_unit"], "ns");
  }
  EXPECT_EQ(b[0]["name"], "velobench/avx2/t1/N3/p1/buffered");
  EXPECT_EQ(b[0]["run_type"], "iteration");
  EXPECT_DOUBLE_EQ(b[0]["real_time"].get<double>(), 1e6);   // 1000 events/s = 1e6 ns per event
  EXPECT_DOUBLE_EQ(b[0]["cpu_time"].get<double>(), 2e6);    // two busy threads, no task clock
  EXPECT_DOUBLE_EQ(b[2]["items_per_second"].get<double>(), 4000);
  EXPECT_EQ(b[3]["name"], "velobench/avx2/t1/N3/p1/buffered_mean");
  EXPECT_EQ(b[3]["aggregate_name"], "mean");
  EXPECT_DOUBLE_EQ(b[4]["real_time"].get<double>(), 5e5);  // median of 1e6, 5e5, 2.5e5
  EXPECT_EQ(b[6]["aggregate_name"], "cv");
  EXPECT_EQ(b[6]["aggregate_unit"], "percentage");
}
