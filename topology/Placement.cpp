#include "topology/Placement.h"

#include <algorithm>
#include <map>
#include <set>

#include "events/Error.h"

namespace velobench {

namespace {

struct ModeRow {
  BindMode mode;
  const char* name;
};
constexpr ModeRow kModes[] = {{BindMode::None, "none"}, {BindMode::Thread, "thread"}, {BindMode::Core, "core"},    {BindMode::L3, "l3"},
                              {BindMode::Die, "die"},   {BindMode::Numa, "numa"},     {BindMode::Package, "package"}};

[[noreturn]] void refuse(const MachineTopology& m, const std::string& why) {
  throwInputError("--bind", why + "; the machine (" + m.origin + ") has " + m.summary());
}

int domainOf(const ProcessingUnit& pu, BindMode m) {
  switch (m) {
    case BindMode::L3: return pu.l3;
    case BindMode::Die: return pu.die;
    case BindMode::Numa: return pu.numa;
    case BindMode::Package: return pu.package;
    default: return 0;
  }
}

const char* domainLabel(BindMode m) {
  switch (m) {
    case BindMode::L3: return "L3";
    case BindMode::Die: return "die";
    case BindMode::Numa: return "NUMA";
    default: return "package";
  }
}

// The order workers take PUs in: the first hardware thread of every core, then the second, ...
// (or core by core with smtFirst).
std::vector<const ProcessingUnit*> fillOrder(std::vector<const ProcessingUnit*> pus, bool smtFirst) {
  std::stable_sort(pus.begin(), pus.end(), [&](const ProcessingUnit* a, const ProcessingUnit* b) {
    if (smtFirst) return a->core != b->core ? a->core < b->core : a->smtRank < b->smtRank;
    return a->smtRank != b->smtRank ? a->smtRank < b->smtRank : a->core < b->core;
  });
  return pus;
}

std::vector<int> osList(const std::vector<const ProcessingUnit*>& pus) {
  std::vector<int> out;
  for (const auto* p : pus) out.push_back(p->os);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

const char* bindModeName(BindMode m) {
  for (const auto& r : kModes)
    if (r.mode == m) return r.name;
  return "?";
}

const char* bindModeNames() { return "none|thread|core|l3|die|numa|package"; }

BindMode parseBindMode(const std::string& name) {
  for (const auto& r : kModes)
    if (name == r.name) return r.mode;
  throwInputError("--bind", "unknown mode '" + name + "' (one of " + bindModeNames() + ")");
}

int ProcessPlacement::threads() const {
  int n = 0;
  for (const auto& a : arenas) n += static_cast<int>(a.workers.size());
  return n;
}

std::vector<int> Placement::boundCpus() const {
  std::set<int> all;
  for (const auto& p : processes)
    for (const auto& a : p.arenas)
      for (const auto& w : a.workers) all.insert(w.cpus.begin(), w.cpus.end());
  return {all.begin(), all.end()};
}

std::string cpuListString(const std::vector<int>& cpusIn) {
  std::vector<int> cpus = cpusIn;
  std::sort(cpus.begin(), cpus.end());
  std::string out;
  for (std::size_t i = 0; i < cpus.size();) {
    std::size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!out.empty()) out.push_back(',');
    out.append(std::to_string(cpus[i]));
    if (j > i) {
      out.push_back('-');
      out.append(std::to_string(cpus[j]));
    }
    i = j + 1;
  }
  return out;
}

Placement planPlacement(const MachineTopology& m, const PlacementRequest& req) {
  if (req.processes < 1 || req.threads < 1) refuse(m, "processes and threads must be at least 1");
  const int hw = static_cast<int>(m.pus.size());
  if (req.processes * req.threads > hw)
    refuse(m, std::to_string(req.processes) + " process(es) x " + std::to_string(req.threads) + " thread(s) exceed its hardware threads");
  Placement plan;
  plan.request = req;
  std::vector<const ProcessingUnit*> all;
  for (const auto& p : m.pus) all.push_back(&p);

  if (req.bind == BindMode::None) {
    for (int p = 0; p < req.processes; ++p) {
      ArenaPlacement arena{"machine", osList(all), std::vector<WorkerPlacement>(static_cast<std::size_t>(req.threads))};
      plan.processes.push_back({arena.cpus, {arena}});
    }
    return plan;
  }

  if (req.bind == BindMode::Thread || req.bind == BindMode::Core) {
    // Cores split into P contiguous groups; each process fills its own.
    if (req.processes > m.cores) refuse(m, std::to_string(req.processes) + " processes need at least as many cores");
    const int perProcess = m.cores / req.processes;
    for (int p = 0; p < req.processes; ++p) {
      std::vector<const ProcessingUnit*> mine;
      for (const auto* pu : all)
        if (pu->core >= p * perProcess && pu->core < (p + 1) * perProcess) mine.push_back(pu);
      if (static_cast<int>(mine.size()) < req.threads)
        refuse(m, std::to_string(req.threads) + " threads per process do not fit the " + std::to_string(mine.size()) +
                      " hardware threads of " + std::to_string(perProcess) + " core(s) each process gets");
      ArenaPlacement arena;
      arena.cpus = osList(mine);
      arena.domain = "cores " + std::to_string(p * perProcess) + "-" + std::to_string((p + 1) * perProcess - 1);
      const auto order = fillOrder(mine, req.smtFirst);
      for (int t = 0; t < req.threads; ++t) {
        const ProcessingUnit* pu = order[static_cast<std::size_t>(t)];
        WorkerPlacement w;
        if (req.bind == BindMode::Thread)
          w.cpus = {pu->os};
        else
          for (const auto& q : m.pus)
            if (q.core == pu->core) w.cpus.push_back(q.os);
        arena.workers.push_back(w);
      }
      plan.processes.push_back({arena.cpus, {arena}});
    }
    return plan;
  }

  // Domain levels: processes take whole domains; one arena per domain in each process.
  std::map<int, std::vector<const ProcessingUnit*>> domains;
  for (const auto* pu : all) {
    const int d = domainOf(*pu, req.bind);
    if (d < 0) refuse(m, std::string("--bind ") + bindModeName(req.bind) + ": hwloc reports no " + domainLabel(req.bind) + " level");
    domains[d].push_back(pu);
  }
  const int nd = static_cast<int>(domains.size());
  if (req.processes > nd || nd % req.processes != 0)
    refuse(m, std::to_string(req.processes) + " process(es) cannot share its " + std::to_string(nd) + " " + domainLabel(req.bind) +
                  " domain(s) evenly");
  const int perProcess = nd / req.processes;
  std::vector<std::pair<int, std::vector<const ProcessingUnit*>>> list(domains.begin(), domains.end());
  for (int p = 0; p < req.processes; ++p) {
    ProcessPlacement proc;
    std::vector<std::vector<const ProcessingUnit*>> orders;
    int capacity = 0;
    for (int k = 0; k < perProcess; ++k) {
      const auto& [id, pus] = list[static_cast<std::size_t>(p * perProcess + k)];
      ArenaPlacement arena;
      arena.domain = std::string(domainLabel(req.bind)) + " " + std::to_string(id);
      arena.cpus = osList(pus);
      proc.arenas.push_back(arena);
      orders.push_back(fillOrder(pus, req.smtFirst));
      capacity += static_cast<int>(pus.size());
    }
    if (req.threads > capacity)
      refuse(m, std::to_string(req.threads) + " threads per process do not fit the " + std::to_string(capacity) + " hardware threads of its " +
                    std::to_string(perProcess) + " " + domainLabel(req.bind) + " domain(s)");
    // Threads dealt round-robin over the process's domains, skipping full ones.
    for (int t = 0, k = 0; t < req.threads; k = (k + 1) % perProcess) {
      auto& arena = proc.arenas[static_cast<std::size_t>(k)];
      if (arena.workers.size() >= orders[static_cast<std::size_t>(k)].size()) continue;
      arena.workers.push_back({arena.cpus});
      ++t;
    }
    std::erase_if(proc.arenas, [](const ArenaPlacement& a) { return a.workers.empty(); });
    for (const auto& a : proc.arenas) proc.cpus.insert(proc.cpus.end(), a.cpus.begin(), a.cpus.end());
    std::sort(proc.cpus.begin(), proc.cpus.end());
    plan.processes.push_back(proc);
  }
  return plan;
}

}  // namespace velobench
