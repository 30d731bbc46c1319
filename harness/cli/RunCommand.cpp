// `velobench run`: the throughput benchmark of one configuration (a cell): the placement plan,
// repetitions, each with the frequency probes before and after it (and on an idle core during
// it), the counters, the per-event and per-stage times, the physics figures when the input has
// truth; one process or several started together. Writes a results file of one cell.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "events/Error.h"
#include "harness/CellResult.h"
#include "harness/Clock.h"
#include "harness/Counters.h"
#include "harness/EventSource.h"
#include "harness/FrequencyProbe.h"
#include "harness/GbenchJson.h"
#include "harness/ProcessGroup.h"
#include "harness/ResultsFile.h"
#include "harness/ResultsWriter.h"
#include "harness/RunContext.h"
#include "harness/ThroughputRun.h"
#include "harness/cli/Commands.h"
#include "harness/cli/PipelineOptions.h"
#include "harness/cli/RunOptions.h"
#include "topology/Binding.h"
#include "topology/TopologyReport.h"
#include "validation/Validation.h"

namespace velobench::cli {

namespace {

// Samples the scalar clock on one idle PU every 50 ms while a repetition runs (about 2% of that
// core's time, on a core no worker uses).
class IdleCoreProbe {
public:
  explicit IdleCoreProbe(int cpu) : m_cpu(cpu) {
    if (cpu < 0) return;
    m_thread = std::thread([this] {
      bindThisThread({m_cpu});
      while (!m_stop.load()) {
        m_ghz.push_back(measureFrequency(FrequencyClass::Scalar, 0.001) / 1e9);
        for (int i = 0; i < 50 && !m_stop.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  IdleCoreProbe(const IdleCoreProbe&) = delete;
  IdleCoreProbe& operator=(const IdleCoreProbe&) = delete;
  // A run that throws leaves without finish(): the thread is stopped here, not left joinable.
  ~IdleCoreProbe() { stop(); }
  nlohmann::json finish() {
    if (m_cpu < 0) return nullptr;
    stop();
    const Distribution d = describe(m_ghz);
    return {{"cpu", m_cpu}, {"class", "scalar"}, {"samples", d.count}, {"median_ghz", d.median}, {"min_ghz", d.min}, {"max_ghz", d.max}};
  }

private:
  void stop() {
    m_stop = true;
    if (m_thread.joinable()) m_thread.join();
  }

  int m_cpu;
  std::atomic<bool> m_stop{false};
  std::vector<double> m_ghz;
  std::thread m_thread;
};

// A PU on a core where the plan binds nothing, if there is one.
int idleCpu(const MachineTopology& machine, const Placement& plan) {
  if (plan.request.bind == BindMode::None) return -1;
  const auto bound = plan.boundCpus();
  std::vector<int> busyCores;
  for (const auto& pu : machine.pus)
    if (std::binary_search(bound.begin(), bound.end(), pu.os)) busyCores.push_back(pu.core);
  for (const auto& pu : machine.pus)
    if (std::find(busyCores.begin(), busyCores.end(), pu.core) == busyCores.end()) return pu.os;
  return -1;
}

// The original arguments with the options a child must not inherit removed.
std::vector<std::string> childArguments(const std::vector<std::string>& args, std::size_t events) {
  // The events as the parent resolved them (--min-time measures on each process otherwise).
  static const std::vector<std::string> drop = {"--json", "--gbench-json", "--repetitions", "-r", "--events", "-e", "--min-time"};
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    bool dropped = false;
    for (const auto& d : drop) {
      if (a == d) {
        ++i;  // and its value
        dropped = true;
      } else if (a.rfind(d + "=", 0) == 0) {
        dropped = true;
      }
    }
    if (!dropped) out.push_back(a);
  }
  out.insert(out.end(), {"--repetitions", "1", "--no-probe", "--no-physics", "--events", std::to_string(events)});
  return out;
}

std::vector<std::uint64_t> ticksOf(const nlohmann::json& j) { return j.at("done_ticks").get<std::vector<std::uint64_t>>(); }

}  // namespace

void addRunCommand(CLI::App& app, Common& common) {
  auto opt = std::make_shared<RunOptions>();
  opt->input = defaultDataPath("minbias.vpev");
  auto* cmd = app.add_subcommand("run", "Throughput benchmark of the full reconstruction (one cell of a matrix)");
  opt->add(cmd);
  cmd->callback([opt, &common] {
    const RunOptions& o = *opt;
    checkOutputsWritable({{"--json", o.json}, {"--gbench-json", o.gbenchJson}});
    if (o.json == "-" || o.gbenchJson == "-") reserveStdoutForData();
    const MachineTopology machine = MachineTopology::discover();
    const Placement plan = planPlacement(machine, o.placementRequest());
    const FeedMode feed = o.feedMode();
    if (o.pipeline.hits == "mc" && feed == FeedMode::Buffered)
      throwInputError("--hits mc", "the double-buffered source carries raw banks only; use --source direct with --hits mc");
    const BackendChoice choice = o.pipeline.chooseBackend();
    if (!choice.note.empty() && o.processIndex < 0) std::fprintf(stderr, "velobench: %s\n", choice.note.c_str());
    const GecConfig gecConfig = o.pipeline.gecConfig();
    const EventSource source(o.input, common.geometryPath, gecConfig, o.pipeline.pileupMix, o.pipeline.timeResolution);
    o.pipeline.checkTimeResolution(o.input, source.allHaveTimes());
    if (o.pipeline.hits == "mc" && !source.allHaveTruth()) throwInputError(o.input, "--hits mc needs events with MC clusters");
    const PipelineConfig config = o.pipeline.pipelineConfig(choice.selected, o.pipeline.candidates);
    std::size_t total = o.eventsPerProcess(source.size(), 0);  // with --min-time, set after the physics pass
    const CounterPlan counters(o.instrumentation ? o.counterNames() : std::vector<std::string>{});

    ThroughputSpec spec;
    spec.events = total;
    spec.feed = feed;
    spec.instrumented = o.instrumentation;
    spec.counters = &counters;
    if (const char* fault = std::getenv("VELOBENCH_FAULT_AT_EVENT"); fault && *fault) {  // the harness tests' fault injection
      char* end = nullptr;
      spec.failAtEvent = std::strtoull(fault, &end, 10);
      if (*end) throwInputError(std::string("VELOBENCH_FAULT_AT_EVENT=") + fault, "not an event number");
    }

    if (o.processIndex >= 0) {  // one process of a group, started by the parent
      if (o.processIndex >= static_cast<int>(plan.processes.size())) throwInputError("--process-index", "outside the plan");
      const ProcessSync sync = parseProcessSync(o.processSync);
      spec.placement = plan.processes[static_cast<std::size_t>(o.processIndex)];
      spec.beforeStart = [&] { sync.arriveAndWait(); };
      const ThroughputResult r = runThroughput(source, config, spec);
      writeJsonFile(o.processResult, processJson(r, &counters, spec.placement, true));
      return;
    }

    nlohmann::json cell;
    cell["id"] = o.cellId(choice.selected);
    cell["config"] = o.configJson(choice);
    cell["plan"] = toJson(plan);
    cell["status"] = "ok";

    // The physics once (it does not depend on repetition or placement), and each event's tracks,
    // which every repetition's timed events must give again.
    std::vector<std::uint32_t> tracksPerEvent(source.size());
    {
      Reconstruction reco(source.geometry(), config);
      std::uint64_t tracks = 0, hits = 0, superPixels = 0, mcClusters = 0;
      Validator validator;
      const bool physics = o.physics && source.allHaveTruth();
      double recoSeconds = 0;
      for (std::size_t i = 0; i < source.size(); ++i) {
        const auto r0 = std::chrono::steady_clock::now();
        reco.run(source[i]);
        recoSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
        tracksPerEvent[i] = static_cast<std::uint32_t>(reco.tracks().size());
        tracks += reco.tracks().size();
        hits += reco.hits().size();
        superPixels += source[i].banks.superPixelCount();
        mcClusters += source[i].truth.clusters.size();
        if (physics) validator.addEvent(source[i].truth, reco.trackMcClusters(source[i].truth));
      }
      cell["tracks"] = tracks;
      // --min-time's time per event: the faster of this pass (on cold buffers) and a second one,
      // so that one preemption or a burst of another process's work in a pass of a few tens of
      // ms does not cut the timed events by a large factor.
      if (o.minTime > 0) {
        const auto r0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < source.size(); ++i) reco.run(source[i]);
        recoSeconds = std::min(recoSeconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count());
      }
      total = o.eventsPerProcess(source.size(), recoSeconds / static_cast<double>(source.size()));
      spec.events = total;
      cell["config"]["events_per_process"] = total;
      // What the cost is measured against (issue of occupancy): per event of the run's events.
      const double n = static_cast<double>(source.size());
      cell["occupancy"] = {{"pileup_mix", source.pileupMix()},
                           {"super_pixels_per_event", superPixels / n},
                           {"hits_per_event", hits / n},
                           {"mc_clusters_per_event", source.allHaveTruth() ? nlohmann::json(mcClusters / n) : nlohmann::json()}};
      if (physics) cell["physics"] = toJson(validator.result());
    }

    const int bits = backendInfo(choice.selected).lanes * 32;
    std::vector<FrequencyClass> classes = {FrequencyClass::Scalar};
    if (bits > 32)
      for (auto c : classesOfWidth(bits)) classes.push_back(c);
    std::vector<int> probeCpus = plan.boundCpus();
    if (probeCpus.empty())
      for (const auto& pu : machine.pus) probeCpus.push_back(pu.os);
    const int idle = idleCpu(machine, plan);

    const std::uint64_t expected = expectedTracks(tracksPerEvent, total);
    cell["repetitions"] = nlohmann::json::array();
    for (int rep = 0; rep < o.repetitions; ++rep) {
      nlohmann::json r;
      r["round"] = o.round >= 0 ? o.round : rep;
      if (o.probe) r["frequency"]["before"] = probeFrequencies(probeCpus, 0.002, classes);
      IdleCoreProbe during(o.probe ? idle : -1);
      if (plan.processes.size() == 1) {
        spec.placement = plan.processes[0];
        const ThroughputResult t = runThroughput(source, config, spec);
        checkTimedTracks(t.tracks, expected, o.input);
        nlohmann::json p = processJson(t, &counters, spec.placement, false);
        r.update(p);
        r["worker_threads_planned"] = spec.placement.threads();
        r["processes"] = nlohmann::json::array({p});
      } else {
        const auto children = runProcessGroup(static_cast<int>(plan.processes.size()), childArguments(common.arguments, total));
        std::vector<std::vector<std::uint64_t>> ticks;
        double wall = 0;
        bool verified = true;
        int used = 0, planned = 0;
        r["processes"] = nlohmann::json::array();
        for (std::size_t k = 0; k < children.size(); ++k) {
          nlohmann::json c = children[k];
          checkTimedTracks(c.at("tracks").get<std::uint64_t>(), expected, o.input + " (process " + std::to_string(k) + ")");
          ticks.push_back(ticksOf(c));
          c.erase("done_ticks");
          c.erase("start_tick");
          wall = std::max(wall, c.value("wall_seconds", 0.0));
          verified = verified && c.value("binding_verified", false);
          used += c.value("worker_threads_used", 0);
          planned += plan.processes[k].threads();
          r["processes"].push_back(c);
        }
        const CombinedRate combined = combineOverCommonWindow(ticks, tscHz());
        r["events_per_s"] = combined.eventsPerSecond;
        r["events"] = total * children.size();
        r["middle_events"] = combined.events;
        r["middle_seconds"] = combined.seconds;
        r["wall_seconds"] = wall;
        r["binding_verified"] = verified;
        r["worker_threads_used"] = used;
        r["worker_threads_planned"] = planned;
        r["tracks"] = expected * children.size();
      }
      if (o.probe) {
        r["frequency"]["during_idle_core"] = during.finish();
        r["frequency"]["after"] = probeFrequencies(probeCpus, 0.002, classes);
      }
      cell["repetitions"].push_back(r);
    }
    summariseCell(cell, o.thresholds);

    const auto& last = cell["repetitions"].back();
    std::printf("backend %s (requested %s), %d process(es) x %d thread(s), --bind %s, N = %d, source %s%s, preset %s\n",
                backendName(choice.selected), backendName(choice.requested), o.processes, o.threads, bindModeName(plan.request.bind),
                config.candidates, feedModeName(feed), o.instrumentation ? "" : ", uninstrumented", o.pipeline.preset.c_str());
    std::printf("events: %zu in the input, %zu after the GEC (%s), %zu per process per repetition\n", source.inputEvents(), source.size(),
                gecConfig.describe().c_str(), total);
    const auto& s = cell["summary"];
    std::printf("throughput: %.1f events/s (median of %d, min %.1f, max %.1f, cv %.2f%%; middle 80%% of events)\n", s["median"].get<double>(),
                o.repetitions, s["min"].get<double>(), s["max"].get<double>(), 100 * s["cv"].get<double>());
    std::printf("tracks: %llu in one pass over the %zu events (the timed events gave the same: %llu per process per repetition)\n",
                (unsigned long long)cell["tracks"].get<std::uint64_t>(), source.size(), (unsigned long long)expected);
    if (last.contains("stage_seconds")) {
      const auto& st = last["stage_seconds"];
      std::printf("stage time, summed over threads (s): preparation %.3f, seeding %.3f, extending %.3f, merging %.3f, fit %.3f\n",
                  st["preparation"].get<double>(), st["seeding"].get<double>(), st["extending"].get<double>(), st["merging"].get<double>(),
                  st["fit"].get<double>());
      // The figure the README and the notes quote: CPU time per event in each stage.
      const double perEvent = 1e6 / std::max<double>(1, last.value("events", 0));
      std::printf("stage time per event (us, last repetition): preparation %.1f, seeding %.1f, extending %.1f, merging %.1f, fit %.1f\n",
                  perEvent * st["preparation"].get<double>(), perEvent * st["seeding"].get<double>(), perEvent * st["extending"].get<double>(),
                  perEvent * st["merging"].get<double>(), perEvent * st["fit"].get<double>());
    }
    if (last.contains("frequency"))
      std::printf("frequency (scalar probe, median over the plan's PUs): %.2f GHz before, %.2f GHz after\n",
                  last["frequency"]["before"]["median_ghz"]["scalar"].get<double>(), last["frequency"]["after"]["median_ghz"]["scalar"].get<double>());
    if (o.instrumentation) std::printf("counters: %s\n", describeCounters(counters.counters()).c_str());
    std::printf("binding: %s\n", last.value("binding_verified", false) ? "every worker on its planned PUs (read back and sampled)" : "NOT as planned");
    for (const auto& f : cell["flags"]) std::printf("flag: %s\n", f.get<std::string>().c_str());
    if (last.value("bank_errors", 0)) std::printf("bank errors: %d\n", last.value("bank_errors", 0));

    if (!o.json.empty() || !o.gbenchJson.empty()) {
      nlohmann::json results = newResults("run", common.arguments);
      results["machine"] = machineJson(machine, counters, probeFrequencies(probeCpus, 0.002));
      results["build"] = buildJson();
      results["input"] = inputJson(o.input, source, gecConfig);
      results["parameters"] = o.pipeline.parametersJson();
      results["cells"] = nlohmann::json::array({cell});
      writeJsonFiles({{o.json, results}, {o.gbenchJson, o.gbenchJson.empty() ? nlohmann::json() : gbenchJson(results)}});
    }
  });
}

}  // namespace velobench::cli
