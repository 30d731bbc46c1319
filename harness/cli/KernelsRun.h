#pragma once
// The isolated kernels under the harness: velobench-kernels (next to this binary) run with its
// thread pinned by the harness's plan (--bind core, one thread), the harness's counters and
// frequency probes around every benchmark, Google Benchmark's own perf counters where the PMU
// has them; its Google Benchmark JSON becomes the results file's "kernels" section.
#include <nlohmann/json.hpp>
#include <string>

#include "topology/Topology.h"

namespace velobench::cli {

std::string kernelsExecutable();  // VELOBENCH_KERNELS, else velobench-kernels beside velobench
nlohmann::json runKernelBenchmarks(const MachineTopology& machine, const std::string& filter, int repetitions, double minTime = 0.1);

}  // namespace velobench::cli
