#pragma once
// One throughput measurement: the events of a source reconstructed `events` times in all on T
// worker threads (oneTBB), each with its own Reconstruction, after a warm-up in which every
// thread's buffers grow to their size; each event's completion time stamp is kept for the
// middle-80% rate (harness/Statistics.h) and the stage times are summed over the threads.
#include <cstddef>

#include "harness/EventSource.h"
#include "harness/Statistics.h"
#include "reco/Pipeline.h"

namespace velobench {

struct ThroughputResult {
  MiddleRate rate;
  std::size_t events = 0;
  double wallSeconds = 0;  // from the first timed event's start to the last one's end
  StageTicks stages;       // TSC ticks, summed over threads
  BankErrors bankErrors;
};

ThroughputResult runThroughput(const EventSource& source, const PipelineConfig& config, int threads, std::size_t events);

}  // namespace velobench
