// `velobench probe`: the frequency probes on every PU and the counter check alone: what a run
// on this machine can measure, and from which source.
#include <cstdio>

#include "harness/Counters.h"
#include "harness/FrequencyProbe.h"
#include "harness/RunContext.h"
#include "harness/cli/Commands.h"
#include "harness/cli/FiniteRange.h"
#include "topology/Topology.h"

namespace velobench::cli {

void addProbeCommand(CLI::App& app, Common&) {
  struct Options {
    bool json = false;
    double seconds = 0.005;
    std::string counters = "default";
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("probe", "Measure the core clock per instruction class on every PU, and check which counters can be read");
  cmd->add_flag("--json", opt->json, "Print JSON instead of text");
  cmd->add_option("--seconds", opt->seconds, "Length of one probe")->capture_default_str()->check(finiteRange(0.0005, 1.0));
  cmd->callback([opt] {
    const MachineTopology m = MachineTopology::discover();
    std::vector<int> cpus;
    for (const auto& pu : m.pus) cpus.push_back(pu.os);
    const nlohmann::json freq = probeFrequencies(cpus, opt->seconds);
    const CounterPlan counters(defaultCounterNames());
    if (opt->json) {
      std::printf("%s\n", nlohmann::json{{"frequencies", freq}, {"counters", counters.toJson()}, {"papi", counters.papiStatus()}, {"tbb", tbbJson()}}
                              .dump(2)
                              .c_str());
      return;
    }
    std::printf("core clock (GHz), %s\n", freq["method"].get<std::string>().c_str());
    std::printf("  %-10s", "class");
    for (int c : cpus) std::printf(" %6s", ("PU " + std::to_string(c)).c_str());
    std::printf(" %7s\n", "median");
    for (FrequencyClass fc : kAllFrequencyClasses) {
      const std::string cls = frequencyClassName(fc);
      if (!freq["ghz"].contains(cls)) continue;
      const auto& perCpu = freq["ghz"][cls];
      std::printf("  %-10s", cls.c_str());
      for (int c : cpus) std::printf(" %6.3f", perCpu[std::to_string(c)].get<double>());
      std::printf(" %7.3f\n", freq["median_ghz"][cls].get<double>());
    }
    std::printf("counters (%s):\n", counters.papiStatus().c_str());
    for (const auto& c : counters.counters())
      std::printf("  %-17s %-12s %s\n", c.name.c_str(), counterSourceName(c.source), c.detail.c_str());
    const auto tbb = tbbJson();
    std::printf("oneTBB %s, tbbbind %s (placement by hwloc either way)\n", tbb["version"].get<std::string>().c_str(),
                tbb["tbbbind"].get<bool>() ? "loaded" : "not found");
  });
}

}  // namespace velobench::cli
