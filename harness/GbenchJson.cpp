#include "harness/GbenchJson.h"

#include <cmath>
#include <thread>

#include "harness/Statistics.h"

namespace velobench {

nlohmann::json gbenchJson(const nlohmann::json& results) {
  const auto& machine = results.value("machine", nlohmann::json::object());
  double mhz = 0;
  if (machine.contains("frequencies") && machine["frequencies"].contains("median_ghz"))
    mhz = 1000 * machine["frequencies"]["median_ghz"].value("scalar", 0.0);
  nlohmann::json out;
  out["context"] = {{"date", results.value("created", "")},
                    {"host_name", machine.value("hostname", "")},
                    {"executable", results.value("build", nlohmann::json::object()).value("binary", "velobench")},
                    {"num_cpus", machine.contains("topology") ? machine["topology"].value("hardware_threads", 0) : 0},
                    {"mhz_per_cpu", static_cast<int>(std::lround(mhz))},
                    {"cpu_scaling_enabled", false},
                    {"caches", nlohmann::json::array()},
                    {"load_avg", nlohmann::json::array()},
                    {"library_build_type", "release"},
                    {"velobench_schema_version", results.value("schema_version", 0)},
                    {"velobench_commit", results.value("build", nlohmann::json::object()).value("commit", "")}};
  nlohmann::json benchmarks = nlohmann::json::array();
  int family = 0;
  for (const auto& cell : results.value("cells", nlohmann::json::array())) {
    if (cell.value("status", "") != "ok" || !cell.contains("repetitions")) continue;
    const std::string name = "velobench/" + cell.value("id", "cell");
    const int threads = cell["config"].value("threads", 1) * cell["config"].value("processes", 1);
    const auto& reps = cell["repetitions"];
    const int n = static_cast<int>(reps.size());
    std::vector<double> real, cpu, rate;
    for (int i = 0; i < n; ++i) {
      const auto& r = reps[static_cast<std::size_t>(i)];
      const double evps = r.value("events_per_s", 0.0);
      const double realNs = evps > 0 ? 1e9 / evps : 0;
      // CPU time per event: the task clock where it was counted, else every worker busy.
      double cpuNs = realNs * threads;
      if (r.contains("counters") && r["counters"].contains("task-clock") && r.value("events", 0) > 0)
        cpuNs = r["counters"]["task-clock"].get<double>() / r.value("events", 1);
      real.push_back(realNs), cpu.push_back(cpuNs), rate.push_back(evps);
      benchmarks.push_back({{"name", name},
                            {"family_index", family},
                            {"per_family_instance_index", 0},
                            {"run_name", name},
                            {"run_type", "iteration"},
                            {"repetitions", n},
                            {"repetition_index", i},
                            {"threads", threads},
                            {"iterations", r.value("middle_events", 0)},
                            {"real_time", realNs},
                            {"cpu_time", cpuNs},
                            {"time_unit", "ns"},
                            {"items_per_second", evps}});
    }
    const Distribution dr = describe(real), dc = describe(cpu), de = describe(rate);
    const auto stddev = [](const Distribution& d) { return d.cv * d.mean; };
    const auto aggregate = [&](const char* agg, double realValue, double cpuValue, double items, const char* unit) {
      benchmarks.push_back({{"name", name + "_" + agg},
                            {"family_index", family},
                            {"per_family_instance_index", 0},
                            {"run_name", name},
                            {"run_type", "aggregate"},
                            {"repetitions", n},
                            {"threads", threads},
                            {"aggregate_name", agg},
                            {"aggregate_unit", unit},
                            {"iterations", n},
                            {"real_time", realValue},
                            {"cpu_time", cpuValue},
                            {"time_unit", "ns"},
                            {"items_per_second", items}});
    };
    if (n > 1) {
      aggregate("mean", dr.mean, dc.mean, de.mean, "time");
      aggregate("median", dr.median, dc.median, de.median, "time");
      aggregate("stddev", stddev(dr), stddev(dc), stddev(de), "time");
      aggregate("cv", dr.cv, dc.cv, de.cv, "percentage");
    }
    ++family;
  }
  if (results.contains("kernels") && results["kernels"].contains("benchmarks"))
    for (auto b : results["kernels"]["benchmarks"]) {
      if (b.contains("family_index")) b["family_index"] = b["family_index"].get<int>() + family;
      benchmarks.push_back(b);
    }
  out["benchmarks"] = benchmarks;
  return out;
}

}  // namespace velobench
