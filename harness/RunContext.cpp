#include "harness/RunContext.h"

#include <oneapi/tbb/info.h>
#include <oneapi/tbb/version.h>
#include <unistd.h>

#include <filesystem>

#include "harness/BuildStamp.h"
#include "harness/Checksum.h"
#include "harness/Clock.h"
#include "kernels/simd/Backend.h"
#include "topology/TopologyReport.h"

namespace velobench {

std::string selfExecutable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

nlohmann::json buildJson() {
  nlohmann::json flags;
  for (Backend b : kAllBackends) flags[backendName(b)] = backendCompileFlags(b);
#if defined(__clang__)
  const std::string compiler = std::string("Clang ") + __clang_version__;
#else
  const std::string compiler = std::string("GCC ") + __VERSION__;
#endif
  return {{"compiler", compiler},
          {"build_type", VELOBENCH_BUILD_TYPE},
          {"cxx_flags", VELOBENCH_CXX_FLAGS},
          {"backend_flags", flags},
          {"scalar_autovectorised", scalarAutoVectorised()},
          {"commit", VELOBENCH_COMMIT},
          {"dirty", VELOBENCH_DIRTY},
          {"binary", selfExecutable()},
          {"binary_checksum", checksumPath(selfExecutable())}};
}

nlohmann::json tbbJson() {
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
  // tbb::info loads tbbbind with RTLD_DEEPBIND, which the sanitizer runtimes refuse to run with.
  return {{"version", TBB_VERSION_STRING},
          {"tbbbind", false},
          {"numa_nodes_seen", 0},
          {"placement", "hwloc (every worker bound by the harness); tbbbind not queried in a sanitizer build"}};
#endif
  const auto nodes = tbb::info::numa_nodes();
  const bool bound = !(nodes.size() == 1 && nodes[0] == -1);
  return {{"version", TBB_VERSION_STRING},
          {"tbbbind", bound},
          {"numa_nodes_seen", bound ? static_cast<int>(nodes.size()) : 0},
          {"placement", "hwloc (every worker bound by the harness)"}};
}

nlohmann::json machineJson(const MachineTopology& machine, const CounterPlan& counters, const nlohmann::json& frequencies) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  nlohmann::json j;
  j["hostname"] = host;
  j["topology"] = toJson(machine);
  j["tsc_hz"] = tscHz();
  j["frequencies"] = frequencies;
  j["counters"] = counters.toJson();
  j["papi"] = counters.papiStatus();
  j["tbb"] = tbbJson();
  nlohmann::json backends;
  for (Backend b : kAllBackends) backends[backendName(b)] = cpuSupports(b);
  j["backends_supported"] = backends;
  return j;
}

nlohmann::json inputJson(const std::string& path, const EventSource& source, const GecConfig& gec) {
  return {{"file", path},
          {"checksum", checksumPath(path)},
          {"events", source.inputEvents()},
          {"events_after_gec", source.size()},
          {"gec", gec.describe()},
          {"has_truth", source.allHaveTruth()}};
}

}  // namespace velobench
