#pragma once
// The JSON of a measured cell (results/README.md): one process's throughput figures, one
// repetition, and the summary over repetitions with its flags. A cell is flagged, never silently
// averaged, when its repetitions spread more than `cvThreshold` (coefficient of variation), when
// the probed frequency moved by more than `frequencyThreshold` (relative) between or within its
// repetitions, when a worker was found off its binding, or when oneTBB ran fewer worker threads
// than planned.
#include <nlohmann/json.hpp>

#include "harness/Counters.h"
#include "harness/ThroughputRun.h"
#include "topology/Placement.h"

namespace velobench {

struct FlagThresholds {
  double cv = 0.05;
  double frequency = 0.03;
};

// `withTicks` keeps the completion stamps (a child process's result, for the parent's window).
nlohmann::json processJson(const ThroughputResult& r, const CounterPlan* counters, const ProcessPlacement& placement, bool withTicks);

// Fills cell["summary"] (median, min, max, mean, cv of events_per_s over the repetitions) and
// cell["flags"] (strings) from cell["repetitions"].
void summariseCell(nlohmann::json& cell, const FlagThresholds& thresholds);

}  // namespace velobench
