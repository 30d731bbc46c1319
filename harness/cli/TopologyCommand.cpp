// `velobench topology`: the machine (this one, an hwloc XML export, or a synthetic description)
// and, with --plan, where a run's processes and workers would go.
#include <cstdio>

#include "harness/cli/Commands.h"
#include "kernels/simd/Backend.h"
#include "topology/Placement.h"
#include "topology/TopologyReport.h"

namespace velobench::cli {

void addTopologyCommand(CLI::App& app, Common& common) {
  struct Options {
    bool json = false, plan = false, smt = false;
    std::string xml, synthetic, bind = "core";
    int processes = 1, threads = 1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("topology", "The machine's packages, NUMA nodes, dies, L3 domains, cores and PUs, and a placement plan");
  cmd->add_flag("--json", opt->json, "Print JSON instead of text");
  cmd->add_flag("--plan", opt->plan, "Also print the placement plan of --bind, --processes, --threads, --smt");
  cmd->add_option("--bind", opt->bind, std::string("Placement: ") + bindModeNames())->capture_default_str();
  cmd->add_option("--processes,-p", opt->processes, "Processes")->capture_default_str();
  cmd->add_option("--threads,-t", opt->threads, "Worker threads per process")->capture_default_str();
  cmd->add_flag("--smt", opt->smt, "A core's second hardware thread before the next core");
  auto* xml = cmd->add_option("--topology-xml", opt->xml, "Plan for the machine of this hwloc XML file (lstopo --of xml)")->check(CLI::ExistingFile);
  cmd->add_option("--synthetic", opt->synthetic, "Plan for an hwloc synthetic machine, e.g. \"pack:2 [numa] l3:1 core:16 pu:2\"")->excludes(xml);
  cmd->callback([opt, &common] {
    (void)common;
    const MachineTopology m = !opt->xml.empty()         ? MachineTopology::fromXml(opt->xml)
                              : !opt->synthetic.empty() ? MachineTopology::fromSynthetic(opt->synthetic)
                                                        : MachineTopology::discover();
    std::optional<Placement> plan;
    if (opt->plan) plan = planPlacement(m, {parseBindMode(opt->bind), opt->processes, opt->threads, opt->smt});
    if (opt->json) {
      nlohmann::json j = {{"topology", toJson(m)}};
      if (plan) j["placement"] = toJson(*plan);
      if (m.isThisMachine) {
        nlohmann::json b;
        for (Backend be : kAllBackends) b[backendName(be)] = cpuSupports(be);
        j["backends_supported"] = b;
      }
      std::printf("%s\n", j.dump(2).c_str());
      return;
    }
    std::printf("%s", renderTopology(m).c_str());
    if (m.isThisMachine) {
      std::printf("  SIMD backends:");
      for (Backend b : kAllBackends) std::printf(" %s %s", backendName(b), cpuSupports(b) ? "yes" : "no");
      const auto d = defaultBackend();
      std::printf("; default %s%s%s\n", backendName(d.selected), d.note.empty() ? "" : " - ", d.note.c_str());
    }
    if (plan) std::printf("%s", renderPlacement(*plan).c_str());
  });
}

}  // namespace velobench::cli
