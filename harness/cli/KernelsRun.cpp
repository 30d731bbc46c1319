#include "harness/cli/KernelsRun.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "events/Error.h"
#include "harness/Counters.h"
#include "harness/RunContext.h"
#include "harness/TemporaryFolder.h"
#include "harness/cli/ChildProcess.h"
#include "topology/Placement.h"

namespace velobench::cli {

std::string kernelsExecutable() {
  if (const char* env = std::getenv("VELOBENCH_KERNELS")) return env;
  return (std::filesystem::path(selfExecutable()).parent_path() / "velobench-kernels").string();
}

nlohmann::json runKernelBenchmarks(const MachineTopology& machine, const std::string& filter, int repetitions, double minTime) {
  const std::string exe = kernelsExecutable();
  if (access(exe.c_str(), X_OK) != 0) throwInputError(exe, "velobench-kernels not found (build it, or set VELOBENCH_KERNELS)");
  const Placement plan = planPlacement(machine, {BindMode::Core, 1, 1, false});
  const auto& cpus = plan.processes[0].arenas[0].workers[0].cpus;
  std::string cpuList;
  for (int c : cpus) {
    if (!cpuList.empty()) cpuList.push_back(',');
    cpuList.append(std::to_string(c));
  }
  // Google Benchmark's own counters need libpfm and a PMU: only where the hardware ones open.
  const CounterPlan counters({"cycles", "instructions"});
  const bool pmu = counters.counters()[0].source != CounterSource::Unavailable && counters.counters()[1].source != CounterSource::Unavailable;
  const TemporaryFolder folder("velobench-kernels");
  const std::string out = folder.file("kernels.json"), log = folder.file("kernels.log");
  std::vector<std::string> args = {exe,
                                   "--velobench_harness",
                                   "--velobench_cpus=" + cpuList,
                                   "--benchmark_filter=" + filter,
                                   "--benchmark_repetitions=" + std::to_string(repetitions),
                                   "--benchmark_min_time=" + std::to_string(minTime),
                                   "--benchmark_out=" + out,
                                   "--benchmark_out_format=json"};
  if (pmu) args.push_back("--benchmark_perf_counters=CYCLES,INSTRUCTIONS");
  const int status = runChild(args, log);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string failure = lastLine(log);
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) throwInputError(exe, "failed: " + failure);
  nlohmann::json gb = nlohmann::json::parse(text.str(), nullptr, false);
  // Google Benchmark exits 0 when the filter is not a regular expression or matches nothing, and
  // writes no file; its last line says which.
  if (gb.is_discarded() || !gb.contains("benchmarks"))
    throwInputError("--filter", "'" + filter + "': velobench-kernels ran no benchmark (" + (failure.empty() ? "no message" : failure) + ")");
  return {{"executable", exe},
          {"filter", filter},
          {"bound_cpus", cpus},
          {"counters", pmu ? "Google Benchmark perf counters (CYCLES, INSTRUCTIONS) and the harness's"
                           : "the harness's (no PMU for Google Benchmark's --benchmark_perf_counters): " + std::string("per iteration, over each benchmark's whole run")},
          {"context", gb["context"]},
          {"benchmarks", gb["benchmarks"]}};
}

}  // namespace velobench::cli
