// `velobench kernels`: the kernel benchmarks (velobench-kernels) under the harness, into a
// results file of kind "kernels" (and Google Benchmark's own JSON with --gbench-json).
#include <cstdio>

#include "harness/Counters.h"
#include "harness/FrequencyProbe.h"
#include "harness/GbenchJson.h"
#include "harness/ResultsFile.h"
#include "harness/ResultsWriter.h"
#include "harness/RunContext.h"
#include "harness/cli/Commands.h"
#include "harness/cli/FiniteRange.h"
#include "harness/cli/KernelsRun.h"

namespace velobench::cli {

void addKernelsCommand(CLI::App& app, Common& common) {
  struct Options {
    std::string filter = ".", out, gbench;
    int repetitions = 3;
    double minTime = 0.1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("kernels", "Kernel benchmarks (velobench-kernels) pinned, with counters and frequencies, into a results file");
  cmd->add_option("--filter", opt->filter, "Benchmarks matching this regex")->capture_default_str();
  cmd->add_option("--repetitions,-r", opt->repetitions, "Repetitions")->capture_default_str()->check(CLI::Range(1, 100));
  cmd->add_option("--min-time", opt->minTime, "Seconds per benchmark repetition")->capture_default_str()->check(finiteRange(0.001, 3600.0));
  cmd->add_option("--out,-o", opt->out, "Results file")->required();
  cmd->add_option("--gbench-json", opt->gbench, "Also write Google Benchmark's JSON");
  cmd->callback([opt, &common] {
    checkOutputsWritable({{"--out", opt->out}, {"--gbench-json", opt->gbench}});
    const MachineTopology machine = MachineTopology::discover();
    nlohmann::json results = newResults("kernels", common.arguments);
    std::vector<int> all;
    for (const auto& pu : machine.pus) all.push_back(pu.os);
    results["machine"] = machineJson(machine, CounterPlan(defaultCounterNames()), probeFrequencies(all, 0.002));
    results["build"] = buildJson();
    results["cells"] = nlohmann::json::array();
    results["kernels"] = runKernelBenchmarks(machine, opt->filter, opt->repetitions, opt->minTime);
    writeJsonFiles({{opt->out, results}, {opt->gbench, opt->gbench.empty() ? nlohmann::json() : gbenchJson(results)}});
    std::printf("%zu kernel benchmark entries written to %s\n", results["kernels"]["benchmarks"].size(), opt->out.c_str());
  });
}

}  // namespace velobench::cli
