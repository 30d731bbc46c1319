#pragma once
// One throughput measurement in this process: the events of a source reconstructed on the
// workers of a placement (one oneTBB arena per placement domain, every worker bound through
// hwloc and its binding read back), each worker with its own Reconstruction built on its own
// thread (its buffers first touched where it runs), after a warm-up in which they grow to size.
// The timed phase starts on every worker at once; each event's completion time stamp (TSC) is
// kept for the middle-80% rate, and when instrumented each event's own time, the stage times and
// the counters of every worker.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/Counters.h"
#include "harness/EventFeed.h"
#include "harness/EventSource.h"
#include "harness/Statistics.h"
#include "reco/Pipeline.h"
#include "topology/Placement.h"

namespace velobench {

struct ThroughputSpec {
  ProcessPlacement placement;  // arenas and workers (a worker with no PUs runs unbound)
  std::size_t events = 0;
  FeedMode feed = FeedMode::Buffered;
  bool instrumented = true;               // event and stage times, counters, CPU sampling
  const CounterPlan* counters = nullptr;  // with instrumented
  // Called once every worker is warm, just before the clock starts (the multi-process barrier).
  std::function<void()> beforeStart;
  // Fault injection for the harness's own tests (VELOBENCH_FAULT_AT_EVENT): the worker that takes
  // this event of the timed phase throws, as a bug would. One compare per event.
  std::size_t failAtEvent = static_cast<std::size_t>(-1);
};

struct WorkerReport {
  std::vector<int> boundTo;   // read back after binding
  std::vector<int> cpusSeen;  // sched_getcpu() sampled every 16 events (instrumented)
  std::size_t events = 0;
  std::uint64_t stalls = 0;   // times the buffered feed made it wait
  std::uint64_t tracks = 0;   // reconstructed over its events of the timed phase
};

struct ThroughputResult {
  MiddleRate rate;
  std::size_t events = 0;
  std::uint64_t startTick = 0;             // TSC at the start of the timed phase
  std::vector<std::uint64_t> doneTicks;    // every event's completion, sorted
  double wallSeconds = 0;                  // start to the last completion
  Distribution eventMicroseconds;          // one event's time on its worker (instrumented)
  StageTicks stages;                       // TSC ticks summed over workers (instrumented)
  std::vector<std::uint64_t> counterSums;  // indexed like spec.counters->counters()
  std::vector<WorkerReport> workers;
  BankErrors bankErrors;
  std::uint64_t tracks = 0;   // over every worker: what checkTimedTracks compares
  int workerThreadsUsed = 0;  // distinct threads that ran a worker (oneTBB could run two on one)
};

// A worker's InputError is rethrown as it was; any other exception (a bug) as a runtime_error
// naming the worker and its CPUs, after the other workers have finished.
ThroughputResult runThroughput(const EventSource& source, const PipelineConfig& config, const ThroughputSpec& spec);

// What was timed must be what was validated: the tracks a run of `total` events, cycling over the
// source's, reconstructs, from one pass's tracks per event (the physics pass), and the check of a
// run's count against it (a runtime_error naming both counts: the workers saw other events, or
// others' parts, than the input's, as when the buffered feed dropped the SP times).
std::uint64_t expectedTracks(const std::vector<std::uint32_t>& tracksPerEvent, std::size_t total);
void checkTimedTracks(std::uint64_t timed, std::uint64_t expected, const std::string& what);

}  // namespace velobench
