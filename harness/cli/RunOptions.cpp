#include "harness/cli/RunOptions.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "harness/Counters.h"
#include "harness/cli/FiniteRange.h"

namespace velobench::cli {

void RunOptions::add(CLI::App* cmd) {
  cmd->add_option("--input", input, "Events (.vpev, .mdf, velopix .json or folder)")->capture_default_str()->check(CLI::ExistingPath);
  cmd->add_option("--threads,-t", threads, "Worker threads per process")->capture_default_str()->check(CLI::Range(1, 4096));
  cmd->add_option("--processes,-p", processes, "Processes, started together (one per placement domain with --bind l3|die|numa|package)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--bind", bind, std::string("Placement: ") + bindModeNames())->capture_default_str();
  cmd->add_flag("--smt", smtFirst, "Use a core's second hardware thread before the next core (default: cores first)");
  cmd->add_option("--events,-e", events, "Events per process and repetition, cycling over the input (default: 20 x input, at least 2000)")
      ->check(CLI::Range(0.0, 1e8));
  cmd->add_option("--min-time", minTime,
                  "Events enough for about this many seconds per repetition, at the time per event of the faster of two passes over the input; --events the least, default one pass (default 0: --events alone)")
      ->check(finiteRange(0.0, 3600.0));
  cmd->add_option("--repetitions,-r", repetitions, "Repetitions (median, min, max, coefficient of variation)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--source", source, "Event source: buffered (the paper's double buffering) or direct (workers read the loaded events)")
      ->capture_default_str()
      ->check(CLI::IsMember({"buffered", "direct"}));
  cmd->add_flag("!--no-instrumentation", instrumentation, "Time only event completions: no event or stage times, counters or CPU sampling");
  cmd->add_option("--counters", counters, "Counters per thread: default, none, or a comma-separated list (names of velobench probe, or PAPI events)")
      ->capture_default_str();
  cmd->add_flag("!--no-probe", probe, "Skip the frequency probes around each repetition");
  cmd->add_flag("!--no-physics", physics, "Skip the validation against truth");
  cmd->add_option("--cv-threshold", thresholds.cv, "Flag a cell whose repetitions' coefficient of variation exceeds this")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--frequency-threshold", thresholds.frequency, "Flag a cell whose probed frequency moved by more than this fraction")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--json", json, "Write the results file (results/README.md) to this path");
  cmd->add_option("--gbench-json", gbenchJson, "Also write the repetitions in Google Benchmark's JSON format");
  const char* internal = "";  // not in --help: set by velobench itself
  cmd->add_option("--round", round, "matrix round")->group(internal);
  cmd->add_option("--process-index", processIndex, "process of a group")->group(internal);
  cmd->add_option("--process-sync", processSync, "barrier pipes")->group(internal);
  cmd->add_option("--process-result", processResult, "child result file")->group(internal);
  pipeline.add(cmd, "0.07");
}

PlacementRequest RunOptions::placementRequest() const { return {parseBindMode(bind), processes, threads, smtFirst}; }

FeedMode RunOptions::feedMode() const { return source == "direct" ? FeedMode::Direct : FeedMode::Buffered; }

std::vector<std::string> RunOptions::counterNames() const {
  if (counters == "default") return defaultCounterNames();
  std::vector<std::string> out;
  if (counters == "none") return out;
  std::stringstream s(counters);
  for (std::string name; std::getline(s, name, ',');)
    if (!name.empty()) out.push_back(name);
  return out;
}

std::string RunOptions::cellId(Backend selected) const {
  const std::string prefix = pipeline.tracker == "simd" ? "" : pipeline.tracker + "/";
  std::string id = prefix + std::string(backendName(selected)) + "/t" + std::to_string(threads) + "/N" + std::to_string(pipeline.candidates) + "/p" +
                   std::to_string(processes) + "/" + bind + (smtFirst ? "+smt" : "") + "/" + source;
  if (pipeline.pileupMix > 1) id += "/mix" + std::to_string(pipeline.pileupMix);
  // "/window" since before it was the default: a cell id keeps meaning what it meant.
  if (const Search search = pipeline.parameters().search; pipeline.tracker == "simd" && search != Search::All) id += std::string("/") + searchName(search);
  if (!instrumentation) id += "/uninstrumented";
  return id;
}

nlohmann::json RunOptions::configJson(const BackendChoice& choice) const {
  return {{"backend", backendName(choice.selected)},
          {"backend_requested", backendName(choice.requested)},
          {"backend_note", choice.note},
          {"threads", threads},
          {"processes", processes},
          {"bind", bind},
          {"smt_first", smtFirst},
          {"candidates", pipeline.candidates},
          {"source", source},
          {"instrumentation", instrumentation},
          {"events_per_process", events},
          {"min_time", minTime},
          {"preset", pipeline.preset},
          {"hits", pipeline.hits},
          {"tracker", pipeline.tracker},
          {"pileup_mix", pipeline.pileupMix},
          {"search", searchName(pipeline.parameters().search)},
          {"time_window", pipeline.parameters().timeWindow}};
}

std::size_t RunOptions::eventsPerProcess(std::size_t inputEvents, double secondsPerEvent) const {
  if (!(minTime > 0)) return events ? events : std::max<std::size_t>(2000, 20 * inputEvents);
  const std::size_t least = events ? events : inputEvents;
  if (!(secondsPerEvent > 0)) return least;
  const double wanted = std::ceil(minTime * threads / secondsPerEvent);
  return std::max(least, static_cast<std::size_t>(std::min(wanted, 1e8)));
}

}  // namespace velobench::cli
