#pragma once
// The options of one cell (`velobench run`), which `velobench matrix` passes to its runs.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/CellResult.h"
#include "harness/EventFeed.h"
#include "harness/cli/PipelineOptions.h"
#include "topology/Placement.h"

namespace velobench::cli {

struct RunOptions {
  std::string input, json, gbenchJson;
  int threads = 1, processes = 1, repetitions = 1;
  std::string bind = "core";
  bool smtFirst = false;
  std::size_t events = 0;
  double minTime = 0;  // s; 0: --events alone
  std::string source = "buffered";
  bool instrumentation = true, probe = true, physics = true;
  std::string counters = "default";
  FlagThresholds thresholds;
  int round = -1;  // the matrix round this repetition belongs to (set by the matrix)
  // A process of a group (ProcessGroup.h), set by the parent only.
  int processIndex = -1;
  std::string processSync, processResult;
  PipelineOptions pipeline;

  void add(CLI::App* cmd);
  PlacementRequest placementRequest() const;
  FeedMode feedMode() const;
  std::vector<std::string> counterNames() const;
  std::string cellId(Backend selected) const;
  nlohmann::json configJson(const BackendChoice& choice) const;
  // Events per process and repetition: --events (default 20 x the input, at least 2000), or with
  // --min-time as many as that many seconds take on the process's workers at `secondsPerEvent`
  // (one thread's, measured on the first pass: an estimate, not a bound), at least --events
  // (default one pass over the input).
  std::size_t eventsPerProcess(std::size_t inputEvents, double secondsPerEvent) const;
};

}  // namespace velobench::cli
