#pragma once
// Per-thread event counters. Each requested counter is resolved once per process to a source:
// PAPI first (its preset or native name), then the kernel's perf_event_open (hardware events,
// then the software ones: task-clock, context switches, migrations, page faults), else it is
// recorded unavailable with the reason each source gave. On a VM without a PMU (this machine:
// PAPI sees 0 hardware counters, its perf_event component is disabled) the hardware counters are
// unavailable and the software ones come from perf_event_open; the results say which is which.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace velobench {

enum class CounterSource { Papi, PerfEvent, Unavailable };
const char* counterSourceName(CounterSource s);  // "papi", "perf_event", "unavailable"

struct CounterInfo {
  std::string name;  // as requested: "cycles", "instructions", ..., or a PAPI event name
  CounterSource source = CounterSource::Unavailable;
  std::string detail;  // the event it maps to, or why it is unavailable
};

// One line for a person, the counters grouped by source in the order given: "papi: cycles,
// instructions; perf_event: task-clock; unavailable: llc-misses (velobench probe says why)";
// "none" for an empty list. The results file keeps every counter's source and reason.
std::string describeCounters(const std::vector<CounterInfo>& counters);

// The default list: cycles, instructions, ref-cycles, branch-misses, l1d-misses, llc-misses,
// task-clock, context-switches, cpu-migrations, page-faults.
std::vector<std::string> defaultCounterNames();

class CounterPlan {
public:
  // Tries every name on the calling thread; never throws for an unavailable counter.
  explicit CounterPlan(const std::vector<std::string>& names);
  const std::vector<CounterInfo>& counters() const { return m_counters; }
  nlohmann::json toJson() const;  // [{"name", "source", "detail"}]
  std::string papiStatus() const { return m_papiStatus; }

private:
  std::vector<CounterInfo> m_counters;
  std::string m_papiStatus;
};

// Counts the plan's available counters on the calling thread, from start() to stop(). Values
// are indexed like CounterPlan::counters() (0 for unavailable ones). Not copyable: it owns file
// descriptors and a PAPI event set.
class ThreadCounters {
public:
  explicit ThreadCounters(const CounterPlan& plan);
  ~ThreadCounters();
  ThreadCounters(const ThreadCounters&) = delete;
  ThreadCounters& operator=(const ThreadCounters&) = delete;
  void start();
  void stop();  // adds what was counted since start() to values()
  const std::vector<std::uint64_t>& values() const { return m_values; }

private:
  std::vector<int> m_fds;    // perf_event file descriptors (-1 where not that source)
  int m_papiSet = -1;        // PAPI event set, or -1
  std::vector<std::size_t> m_papiIndex;  // counter index of each event in the PAPI set
  std::vector<long long> m_papiValues;
  std::vector<std::uint64_t> m_start, m_values;
};

// Sums of per-thread values into the results' form: {name: value} for the available counters,
// with derived figures (ipc, per-event rates) where their inputs are there.
nlohmann::json countersJson(const CounterPlan& plan, const std::vector<std::uint64_t>& sums, std::uint64_t events);

}  // namespace velobench
