#include "topology/TopologyReport.h"

#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace velobench {

std::string renderTopology(const MachineTopology& m) {
  std::ostringstream out;
  out << "Machine (" << m.origin << "): " << (m.cpuModel.empty() ? "unknown CPU" : m.cpuModel);
  if (!m.cpuVendor.empty()) out << ", " << m.cpuVendor << " family " << m.cpuFamily << " model " << m.cpuModelNumber;
  out << "\n  " << m.summary() << "\n";
  // package > NUMA > die > L3, one line per innermost group.
  std::map<std::tuple<int, int, int, int>, std::pair<std::set<int>, std::vector<int>>> groups;
  for (const auto& pu : m.pus) {
    auto& g = groups[{pu.package, pu.numa, pu.die, pu.l3}];
    g.first.insert(pu.core);
    g.second.push_back(pu.os);
  }
  int lastPackage = -2, lastNuma = -2, lastDie = -2;
  for (const auto& [key, g] : groups) {
    const auto [pkg, numa, die, l3] = key;
    if (pkg != lastPackage) out << "  Package " << pkg << "\n", lastNuma = lastDie = -2;
    if (numa != lastNuma) out << "    NUMA " << numa << "\n", lastDie = -2;
    std::string indent = "      ";
    if (die >= 0) {
      if (die != lastDie) out << "      Die " << die << "\n";
      indent += "  ";
    }
    lastPackage = pkg, lastNuma = numa, lastDie = die;
    out << indent << (l3 >= 0 ? "L3 " + std::to_string(l3) : std::string("(no L3)")) << ": ";
    const std::vector<int> cores(g.first.begin(), g.first.end());
    out << (cores.size() == 1 ? "core " : "cores ") << cpuListString(cores) << "  PU " << cpuListString(g.second) << "\n";
  }
  if (m.isThisMachine) {
    out << "  kernel: " << m.kernelRelease << ", SMT " << (m.smt.empty() ? "unknown" : m.smt) << ", isolated CPUs "
        << (m.isolatedCpus.empty() ? "none" : m.isolatedCpus) << "\n  ISA:";
    for (const auto& f : m.isaFeatures) out << " " << f;
    out << "\n";
  }
  return out.str();
}

std::string renderPlacement(const Placement& p) {
  std::ostringstream out;
  const auto& r = p.request;
  out << "Plan: --bind " << bindModeName(r.bind) << ", " << r.processes << " process(es) x " << r.threads << " thread(s)"
      << (r.smtFirst ? ", hardware threads of a core before the next core" : ", cores before their second hardware threads") << "\n";
  for (std::size_t i = 0; i < p.processes.size(); ++i) {
    const auto& proc = p.processes[i];
    out << "  process " << i << ": PU " << cpuListString(proc.cpus) << "\n";
    for (const auto& a : proc.arenas) {
      out << "    arena " << a.domain << " (PU " << cpuListString(a.cpus) << "): " << a.workers.size() << " worker(s)";
      for (std::size_t w = 0; w < a.workers.size(); ++w)
        out << (w ? ", " : " on ") << (a.workers[w].cpus.empty() ? std::string("unbound") : cpuListString(a.workers[w].cpus));
      out << "\n";
    }
  }
  return out.str();
}

nlohmann::json toJson(const MachineTopology& m) {
  nlohmann::json pus = nlohmann::json::array();
  for (const auto& pu : m.pus)
    pus.push_back({{"os", pu.os}, {"core", pu.core}, {"l3", pu.l3}, {"die", pu.die}, {"numa", pu.numa}, {"package", pu.package}, {"smt_rank", pu.smtRank}});
  return {{"origin", m.origin},
          {"cpu", {{"vendor", m.cpuVendor}, {"model", m.cpuModel}, {"family", m.cpuFamily}, {"model_number", m.cpuModelNumber}}},
          {"isa_features", m.isaFeatures},
          {"kernel", {{"release", m.kernelRelease}, {"smt", m.smt}, {"isolated_cpus", m.isolatedCpus}}},
          {"packages", m.packages},
          {"numa_nodes", m.numaNodes},
          {"dies", m.dies},
          {"l3_domains", m.l3Domains},
          {"cores", m.cores},
          {"hardware_threads", m.pus.size()},
          {"pus", pus}};
}

nlohmann::json toJson(const Placement& p) {
  nlohmann::json procs = nlohmann::json::array();
  for (const auto& proc : p.processes) {
    nlohmann::json arenas = nlohmann::json::array();
    for (const auto& a : proc.arenas) {
      nlohmann::json workers = nlohmann::json::array();
      for (const auto& w : a.workers) workers.push_back(w.cpus);
      arenas.push_back({{"domain", a.domain}, {"cpus", a.cpus}, {"workers", workers}});
    }
    procs.push_back({{"cpus", proc.cpus}, {"arenas", arenas}});
  }
  return {{"bind", bindModeName(p.request.bind)},
          {"processes", p.request.processes},
          {"threads", p.request.threads},
          {"smt_first", p.request.smtFirst},
          {"plan", procs}};
}

}  // namespace velobench
