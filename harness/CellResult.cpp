#include "harness/CellResult.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "harness/Clock.h"
#include "harness/Statistics.h"

namespace velobench {

namespace {
nlohmann::json distributionJson(const Distribution& d) {
  return {{"count", d.count}, {"median", d.median}, {"min", d.min}, {"max", d.max}, {"mean", d.mean}, {"p10", d.p10}, {"p90", d.p90}, {"cv", d.cv}};
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * x);
  return buf;
}
}  // namespace

nlohmann::json processJson(const ThroughputResult& r, const CounterPlan* counters, const ProcessPlacement& placement, bool withTicks) {
  const auto sec = [](std::uint64_t t) { return double(t) / tscHz(); };
  nlohmann::json j;
  j["events_per_s"] = r.rate.eventsPerSecond;
  j["events"] = r.events;
  j["middle_events"] = r.rate.events;
  j["middle_seconds"] = r.rate.seconds;
  j["wall_seconds"] = r.wallSeconds;
  if (r.eventMicroseconds.count) j["event_microseconds"] = distributionJson(r.eventMicroseconds);
  if (r.eventMicroseconds.count)
    j["stage_seconds"] = {{"preparation", sec(r.stages.preparation)},
                          {"seeding", sec(r.stages.seeding)},
                          {"extending", sec(r.stages.extending)},
                          {"merging", sec(r.stages.merging)},
                          {"fit", sec(r.stages.fit)}};
  if (counters && !r.counterSums.empty()) j["counters"] = countersJson(*counters, r.counterSums, r.events);
  nlohmann::json workers = nlohmann::json::array();
  bool verified = true;
  std::uint64_t stalls = 0;
  std::size_t w = 0;
  for (const auto& arena : placement.arenas)
    for (const auto& planned : arena.workers) {
      const WorkerReport& rep = r.workers[w++];
      std::vector<int> want = planned.cpus;
      std::sort(want.begin(), want.end());
      bool ok = true;
      if (!want.empty()) {
        ok = rep.boundTo == want;
        for (int c : rep.cpusSeen) ok = ok && std::binary_search(want.begin(), want.end(), c);
      }
      verified = verified && ok;
      stalls += rep.stalls;
      workers.push_back({{"arena", arena.domain},
                         {"planned", planned.cpus},
                         {"bound", rep.boundTo},
                         {"cpus_seen", rep.cpusSeen},
                         {"events", rep.events},
                         {"source_stalls", rep.stalls},
                         {"binding_verified", ok}});
    }
  j["workers"] = workers;
  j["binding_verified"] = verified;
  j["source_stalls"] = stalls;
  j["worker_threads_used"] = r.workerThreadsUsed;
  j["bank_errors"] = r.bankErrors.total();
  j["tracks"] = r.tracks;
  if (withTicks) {
    j["start_tick"] = r.startTick;
    j["done_ticks"] = r.doneTicks;
  }
  return j;
}

void summariseCell(nlohmann::json& cell, const FlagThresholds& t) {
  std::vector<double> rates;
  std::vector<std::string> flags;
  std::set<std::string> seen;
  const auto flag = [&](const std::string& f) {
    if (seen.insert(f).second) flags.push_back(f);
  };
  std::vector<double> freqs;  // the scalar probe of every repetition, before and after
  for (const auto& rep : cell["repetitions"]) {
    rates.push_back(rep.value("events_per_s", 0.0));
    if (!rep.value("binding_verified", true)) flag("a worker ran off its binding (see workers)");
    if (rep.value("worker_threads_used", 0) < rep.value("worker_threads_planned", 0)) flag("oneTBB ran fewer worker threads than planned");
    if (rep.contains("frequency"))
      for (const char* when : {"before", "after"})
        if (rep["frequency"].contains(when) && rep["frequency"][when].contains("median_ghz"))
          for (const auto& [cls, ghz] : rep["frequency"][when]["median_ghz"].items())
            if (cls == "scalar") freqs.push_back(ghz.get<double>());
  }
  const Distribution d = describe(rates);
  cell["summary"] = {{"repetitions", d.count}, {"median", d.median}, {"min", d.min}, {"max", d.max}, {"mean", d.mean}, {"cv", d.cv}};
  if (d.count > 1 && d.cv > t.cv) flag("repetitions spread: coefficient of variation " + percent(d.cv) + " > " + percent(t.cv));
  if (freqs.size() >= 2) {
    const auto [lo, hi] = std::minmax_element(freqs.begin(), freqs.end());
    const double moved = (*hi - *lo) / *hi;
    cell["summary"]["frequency_moved"] = moved;
    if (moved > t.frequency) flag("probe frequency moved " + percent(moved) + " > " + percent(t.frequency));
  }
  cell["flags"] = flags;
}

}  // namespace velobench
