#include <cstdio>

#include "harness/cli/Commands.h"
#include "kernels/simd/Backend.h"
#include "topology/Topology.h"

namespace velobench::cli {

void addTopologyCommand(CLI::App& app, Common&) {
  auto* cmd = app.add_subcommand("topology", "Print the machine: packages, NUMA nodes, L3 domains, cores, and the SIMD backends it runs");
  cmd->callback([] {
    std::printf("%s", MachineTopology::discover().render().c_str());
    std::printf("SIMD backends:");
    for (Backend b : kAllBackends) std::printf("  %s %s", backendName(b), cpuSupports(b) ? "yes" : "no");
    const auto d = defaultBackend();
    std::printf("\ndefault backend: %s%s%s\n", backendName(d.selected), d.note.empty() ? "" : " - ", d.note.c_str());
  });
}

}  // namespace velobench::cli
