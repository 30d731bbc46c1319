// `velobench matrix`: every combination of backends, threads, N, processes, sources and
// instrumentation a cell, on --input at each pile-up mix and on each --extra-inputs sample, each
// measured by a `velobench run` of its own; repetitions
// interleaved (round r of every cell, in a shuffled order recorded with its seed, before round
// r+1); every finished repetition written to the results file at once (temporary name and
// rename), so an interrupted matrix keeps them and --resume runs only what is missing.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

#include "events/Error.h"
#include "harness/CellResult.h"
#include "events/ByteReader.h"
#include "harness/Checksum.h"
#include "harness/Counters.h"
#include "harness/FrequencyProbe.h"
#include "harness/GbenchJson.h"
#include "harness/ResultsFile.h"
#include "harness/RunFailure.h"
#include "harness/TemporaryFolder.h"
#include "harness/Statistics.h"
#include "harness/ResultsWriter.h"
#include "harness/RunContext.h"
#include "harness/cli/ChildProcess.h"
#include "harness/cli/Commands.h"
#include "harness/cli/FiniteRange.h"
#include "harness/cli/KernelsRun.h"
#include "harness/cli/ListOption.h"
#include "kernels/CandidateCounts.h"
#include "kernels/simd/Backend.h"
#include "reco/TrackingParameters.h"
#include "topology/Placement.h"
#include "topology/TopologyReport.h"

namespace velobench::cli {

namespace {

volatile sig_atomic_t g_signal = 0;
void onSignal(int s) { g_signal = s; }

struct CellSpec {
  std::string tracker;
  std::string backend;
  int threads, candidates, processes;
  std::string source;
  bool instrumentation;
  int pileupMix = 1;
  std::string search = "all";
  std::string timeWindow;  // ns as given, empty for the preset's
  std::string sample;      // an --extra-inputs file's name, empty for --input
  std::string input;       // the events' path
  std::string id() const {
    std::string s = (tracker == "simd" ? "" : tracker + "/") + backend + "/t" + std::to_string(threads) + "/N" + std::to_string(candidates) + "/p" + std::to_string(processes) + "/" + source;
    if (pileupMix > 1) s += "/mix" + std::to_string(pileupMix);
    if (search != "all") s += "/" + search;
    if (!timeWindow.empty()) s += "/tw" + timeWindow;
    if (!sample.empty()) s += "/in:" + sample;
    return instrumentation ? s : s + "/uninstrumented";
  }
};

struct MatrixOptions {
  std::string input, out, gbenchJson, backends = "all", threads = "1,2", candidates = "3", processes = "1", bind = "core", sources = "buffered",
                                        instrumentation = "on", tracker = "simd", preset = "default", gec = "0.07", kernels, pileupMix = "1",
                                        searches, timeWindows, extraInputs;  // searches: empty for the preset's
  double timeResolution = 0;
  int repetitions = 3;
  std::size_t events = 0;
  double minTime = 0;
  std::uint64_t seed = 0;
  bool resume = false, dryRun = false, smt = false;
  double cvThreshold = 0.05, frequencyThreshold = 0.03;

  // What must be equal for --resume (the output path and the resume/dry-run switches aside).
  nlohmann::json canonical() const {
    nlohmann::json j = {{"input", input},   {"backends", backends}, {"threads", threads},   {"candidates", candidates},     {"processes", processes},
                        {"bind", bind},     {"smt", smt},           {"sources", sources},   {"instrumentation", instrumentation}, {"tracker", tracker},
                        {"preset", preset}, {"gec", gec},           {"events", events},     {"repetitions", repetitions},   {"kernels", kernels},
                        {"cv_threshold", cvThreshold}, {"frequency_threshold", frequencyThreshold}, {"pileup_mix", pileupMix},
                        {"searches", searches}, {"time_windows", timeWindows}, {"time_resolution", timeResolution}};
    if (minTime > 0) j["min_time"] = minTime;  // only where given, so that older files resume
    if (!extraInputs.empty()) j["extra_inputs"] = extraInputs;
    return j;
  }
};

std::string duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

}  // namespace

void addMatrixCommand(CLI::App& app, Common& common) {
  auto opt = std::make_shared<MatrixOptions>();
  opt->input = defaultDataPath("minbias.vpev");
  auto* cmd = app.add_subcommand("matrix", "Benchmark matrix: every combination of the lists a cell, repetitions interleaved, resumable");
  cmd->add_option("--input", opt->input, "Events")->capture_default_str()->check(CLI::ExistingPath);
  cmd->add_option("--extra-inputs", opt->extraInputs,
                  "Further event files (comma-separated), each run at pile-up 1 with every other list of the matrix, in the same shuffled rounds as --input's "
                  "cells: an occupancy curve over --input's --pileup-mix and samples such as the Upgrade 2 events in one interleaved run (cell ids end in /in:NAME)");
  cmd->add_option("--backends", opt->backends, "Backends (comma-separated) or all")->capture_default_str();
  cmd->add_option("--threads,-t", opt->threads, "Thread counts per process")->capture_default_str();
  cmd->add_option("--candidates,-N", opt->candidates, "N values")->capture_default_str();
  cmd->add_option("--processes,-p", opt->processes, "Process counts")->capture_default_str();
  cmd->add_option("--bind", opt->bind, std::string("Placement: ") + bindModeNames())->capture_default_str();
  cmd->add_flag("--smt", opt->smt, "A core's second hardware thread before the next core");
  cmd->add_option("--sources", opt->sources, "Event sources: buffered, direct")->capture_default_str();
  cmd->add_option("--pileup-mix", opt->pileupMix, "Events overlaid per event (comma-separated, e.g. 1,2,4,8: occupancy as a variable)")->capture_default_str();
  cmd->add_option("--searches,--search", opt->searches,
                  "The SIMD tracker's searches: all, window or all,window (velobench run --search; default: the preset's)");
  cmd->add_option("--time-windows,--time-window", opt->timeWindows,
                  "4D tracking's time windows in ns (comma-separated, e.g. 0,0.1; default: the preset's; used only where the events have hit times)");
  cmd->add_option("--time-resolution", opt->timeResolution, "Every cell's time resolution on the SP times, ns (velobench run --time-resolution)")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--instrumentation", opt->instrumentation, "on, off or on,off (event and stage times, counters)")->capture_default_str();
  cmd->add_option("--repetitions,-r", opt->repetitions, "Repetitions of every cell, interleaved")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--events,-e", opt->events, "Events per process and repetition (default as velobench run)")->check(CLI::Range(0.0, 1e8));
  cmd->add_option("--min-time", opt->minTime,
                  "Events enough for about this many seconds per repetition (velobench run --min-time; --events the least): the fast cells run more events")
      ->check(finiteRange(0.0, 3600.0));
  cmd->add_option("--trackers,--tracker", opt->tracker,
                  "Trackers: simd, sbp-fast, sbp-best (comma-separated; the Search by Pair cells run once, on the scalar backend and the first N: "
                  "it is scalar code without N)")
      ->capture_default_str();
  cmd->add_option("--preset", opt->preset, "Tracking parameters: default or paper")->capture_default_str()->check(CLI::IsMember({"default", "paper"}));
  cmd->add_option("--gec", opt->gec, "Global event cut (as velobench run)")->capture_default_str();
  cmd->add_option("--kernels", opt->kernels, "Also run the kernel benchmarks matching this regex (velobench-kernels) into the file");
  cmd->add_option("--seed", opt->seed, "Seed of the cell order of each round (default: from the clock; recorded)");
  cmd->add_option("--cv-threshold", opt->cvThreshold, "Flag cells whose repetitions spread more (coefficient of variation)")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--frequency-threshold", opt->frequencyThreshold, "Flag cells whose probed frequency moved more (fraction)")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--out,-o", opt->out, "Results file (results/README.md)");
  cmd->add_option("--gbench-json", opt->gbenchJson, "Also write the cells in Google Benchmark's JSON format");
  cmd->add_flag("--resume", opt->resume, "Run only the repetitions the results file lacks (same binary, input and options)");
  cmd->add_flag("--dry-run", opt->dryRun, "Print the cells and the estimated time, run nothing");
  cmd->callback([opt, &common] {
    MatrixOptions& o = *opt;
    if (o.searches.empty()) o.searches = searchName(trackingPreset(o.preset).search);  // recorded as run, for --resume
    if (o.out.empty() && !o.dryRun) throwInputError("--out", "a results file is required (or --dry-run)");
    if (o.out == "-") throwInputError("--out", "a matrix writes its file after every repetition and resumes from it: give a file, not -");
    checkOutputsWritable({{"--out", o.out}, {"--gbench-json", o.gbenchJson}});
    if (o.gbenchJson == "-") reserveStdoutForData();
    const MachineTopology machine = MachineTopology::discover();
    const BindMode bind = parseBindMode(o.bind);

    if (const char* env = std::getenv("VELOBENCH_BACKEND"); env && *env) {
      (void)chooseBackend(env);  // a name that is no backend is refused here too
      std::fprintf(stderr, "velobench: VELOBENCH_BACKEND=%s is not used by the matrix: --backends %s chooses its backends\n", env, o.backends.c_str());
    }
    std::vector<std::string> backends = o.backends == "all" ? splitList(backendNameList()) : splitList(o.backends);
    for (auto& b : backends) {
      b.erase(std::remove(b.begin(), b.end(), ' '), b.end());
      if (!parseBackend(b)) throwInputError("--backends", "unknown backend '" + b + "' (" + backendNameList() + ")");
    }
    const auto threads = parseIntList("--threads", o.threads), ns = parseIntList("--candidates", o.candidates),
               procs = parseIntList("--processes", o.processes), mixes = parseIntList("--pileup-mix", o.pileupMix);
    // The bounds of velobench run's options, which each cell's run is given.
    const auto requireWithin = [](const char* option, const std::vector<int>& values, int lo, int hi) {
      for (int v : values)
        if (v < lo || v > hi) throwInputError(option, std::to_string(v) + " is not between " + std::to_string(lo) + " and " + std::to_string(hi));
    };
    requireWithin("--threads", threads, 1, 4096);
    requireWithin("--processes", procs, 1, 1024);
    requireWithin("--pileup-mix", mixes, 1, 64);
    for (int n : ns)
      if (!isCompiledCandidateCount(n)) throwInputError("--candidates", "N = " + std::to_string(n) + " is not compiled in (" + candidateCountList() + ")");
    const auto sources = splitList(o.sources), instr = splitList(o.instrumentation), trackers = splitList(o.tracker), searches = splitList(o.searches);
    for (const auto& s : searches)
      if (s != "all" && s != "window") throwInputError("--searches", "'" + s + "' is not all or window");
    // Kept as written (the cell ids carry them), checked as numbers.
    std::vector<std::string> timeWindows = {""};  // "": the preset's
    if (!o.timeWindows.empty()) {
      timeWindows = splitList(o.timeWindows);
      for (auto& w : timeWindows) {
        w.erase(std::remove(w.begin(), w.end(), ' '), w.end());
        const std::vector<float> value = parseFloatList("--time-windows", w);
        if (value.size() != 1 || !(value[0] >= 0) || !std::isfinite(value[0])) throwInputError("--time-windows", "'" + w + "' ns is not a window (0 for none, or positive)");
      }
    }
    for (const auto& t : trackers)
      if (t != "simd" && t != "sbp-fast" && t != "sbp-best") throwInputError("--trackers", "'" + t + "' is not simd, sbp-fast or sbp-best");
    for (const auto& s : sources)
      if (s != "buffered" && s != "direct") throwInputError("--sources", "'" + s + "' is not buffered or direct");
    for (const auto& s : instr)
      if (s != "on" && s != "off") throwInputError("--instrumentation", "'" + s + "' is not on or off");

    // The events each cell runs on: --input at every --pileup-mix, then each --extra-inputs file
    // at pile-up 1, named in the cell ids by its file name.
    struct Sample {
      std::string path, name;
      int pileupMix;
    };
    std::vector<Sample> samples;
    for (int k : mixes) samples.push_back({o.input, "", k});
    std::vector<std::string> extraInputs = splitList(o.extraInputs);
    for (auto& path : extraInputs) {
      if (!std::filesystem::exists(path)) throwInputError("--extra-inputs", "'" + path + "': no such file or folder");
      std::string name = std::filesystem::path(path).lexically_normal().filename().string();
      if (name.empty()) name = std::filesystem::path(path).lexically_normal().parent_path().filename().string();
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') ch = '_';
      if (name.empty()) throwInputError("--extra-inputs", "'" + path + "': no file name to name its cells by");
      for (const auto& other : samples)
        if (other.name == name) throwInputError("--extra-inputs", "'" + path + "' and '" + other.path + "' both name their cells /in:" + name);
      samples.push_back({path, name, 1});
    }

    // The cells, in a fixed order; the skipped ones say why.
    nlohmann::json cells = nlohmann::json::array();
    std::vector<CellSpec> specs;
    for (const auto& tracker : trackers)
    for (const auto& b : backends)
      for (int t : threads)
        for (int n : ns)
          for (int p : procs)
            for (const auto& s : sources)
              for (const auto& i : instr)
              for (const auto& sample : samples)
              for (const auto& search : searches)
              for (const auto& window : timeWindows) {
                // Search by Pair is scalar code without N, windows or times.
                if (tracker != "simd" && (b != backends.front() || n != ns.front() || search != searches.front() || window != timeWindows.front())) continue;
                const std::string backend = tracker == "simd" ? b : "scalar";
                const int k = sample.pileupMix;
                CellSpec c{tracker, backend, t, n, p, s, i == "on", k, tracker == "simd" ? search : "all", tracker == "simd" ? window : "", sample.name, sample.path};
                nlohmann::json cell = {{"id", c.id()},
                                       {"config",
                                        {{"backend", backend},
                                         {"threads", t},
                                         {"candidates", n},
                                         {"processes", p},
                                         {"bind", o.bind},
                                         {"smt_first", o.smt},
                                         {"source", s},
                                         {"instrumentation", c.instrumentation},
                                         {"preset", o.preset},
                                         {"tracker", tracker},
                                         {"pileup_mix", k},
                                         {"search", c.search}}},
                                       {"status", "pending"},
                                       {"repetitions", nlohmann::json::array()}};
                cell["config"]["time_window"] = c.timeWindow.empty() ? double(trackingPreset(o.preset).timeWindow) : double(std::stof(c.timeWindow));
                if (!sample.name.empty()) cell["config"]["input"] = sample.path;
                if (!cpuSupports(*parseBackend(backend))) {
                  cell["status"] = "skipped";
                  cell["reason"] = "this CPU lacks " + missingCpuFeatures(*parseBackend(backend));
                } else {
                  try {
                    cell["plan"] = toJson(planPlacement(machine, {bind, p, t, o.smt}));
                  } catch (const InputError& e) {
                    cell["status"] = "skipped";
                    cell["reason"] = std::string("plan refused: ") + e.what();
                  }
                }
                cells.push_back(cell);
                specs.push_back(c);
              }

    const std::string binaryChecksum = checksumPath(selfExecutable());
    const std::string inputChecksum = checksumPath(o.input);
    std::vector<std::string> extraChecksums;
    for (const auto& path : extraInputs) extraChecksums.push_back(checksumPath(path));
    nlohmann::json results;
    if (o.resume) {
      if (!std::filesystem::exists(o.out)) throwInputError(o.out, "--resume: no such results file");
      results = readResults(o.out);
      if (results["kind"] != "matrix") throwInputError(o.out, "--resume: a results file of kind " + results["kind"].dump() + ", not a matrix");
      const auto& m = results["matrix"];
      std::vector<std::string> differs;
      if (m.value("binary_checksum", "") != binaryChecksum) differs.push_back("the velobench binary (checksum " + m.value("binary_checksum", "") + " there, " + binaryChecksum + " now)");
      if (m.value("input_checksum", "") != inputChecksum) differs.push_back("the input file's contents");
      if (m.value("extra_input_checksums", nlohmann::json::array()) != nlohmann::json(extraChecksums)) differs.push_back("the --extra-inputs files' contents");
      const nlohmann::json now = o.canonical();
      for (const auto& [k, v] : now.items())
        if (m["options"].value(k, nlohmann::json()) != v) differs.push_back("--" + k + " (" + m["options"].value(k, nlohmann::json()).dump() + " there, " + v.dump() + " now)");
      if (!differs.empty()) {
        throwInputError(o.out, "--resume refused: this matrix was run with a different " + joinList(differs, "; "));
      }
      o.seed = m.value("seed", std::uint64_t(0));
      // Keep what was done; take the cells' statuses from this run's plan (same options, same machine).
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (i < results["cells"].size() && results["cells"][i].value("id", "") == cells[i]["id"]) cells[i] = results["cells"][i];
    } else {
      if (o.seed == 0) o.seed = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count()) & 0xffffffffu;
      results = newResults("matrix", common.arguments);
      if (!o.dryRun) {
        const CounterPlan counters(defaultCounterNames());
        std::vector<int> all;
        for (const auto& pu : machine.pus) all.push_back(pu.os);
        results["machine"] = machineJson(machine, counters, probeFrequencies(all, 0.002));
        results["build"] = buildJson();
        std::printf("counters: %s\n", describeCounters(counters.counters()).c_str());
      }
      results["input"] = {{"file", o.input}, {"checksum", inputChecksum}};
      results["matrix"] = {{"options", o.canonical()}, {"seed", o.seed}, {"binary_checksum", binaryChecksum}, {"input_checksum", inputChecksum}};
      if (!extraChecksums.empty()) results["matrix"]["extra_input_checksums"] = extraChecksums;
    }

    // The work: (round, cell) pairs still missing, round by round, cells shuffled per round.
    struct Task {
      int round;
      std::size_t cell;
      int order;
    };
    std::vector<Task> tasks;
    std::size_t runnable = 0;
    for (const auto& c : cells) runnable += c["status"] != "skipped";
    for (int r = 0; r < o.repetitions; ++r) {
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (cells[i]["status"] != "skipped") order.push_back(i);
      std::mt19937_64 rng(o.seed * 1000003ull + static_cast<std::uint64_t>(r));
      std::shuffle(order.begin(), order.end(), rng);
      for (std::size_t k = 0; k < order.size(); ++k) {
        bool have = false;
        for (const auto& rep : cells[order[k]]["repetitions"]) have = have || rep.value("round", -1) == r;
        if (!have) tasks.push_back({r, order[k], static_cast<int>(k)});
      }
    }

    // Estimated time: measured seconds per repetition of the same backend where the file has
    // them, else an assumed rate (stated).
    const auto estimate = [&](const Task& t) {
      const auto& c = cells[t.cell];
      std::vector<double> secs;
      for (const auto& other : cells)
        if (other["config"]["backend"] == c["config"]["backend"])
          for (const auto& rep : other["repetitions"]) secs.push_back(rep.value("run_seconds", 0.0));
      if (!secs.empty()) return *std::max_element(secs.begin(), secs.end());
      const std::size_t events = o.events ? o.events : 2000;
      const double perThread = c["config"]["backend"] == "scalar" ? 450.0 : 3000.0;
      const double run = double(events) / perThread / std::max(1, c["config"]["threads"].get<int>());
      return 1.5 + (o.minTime > 0 ? std::max(run, o.minTime) : run);
    };
    double estimated = 0;
    for (const auto& t : tasks) estimated += estimate(t);

    if (o.dryRun) {
      std::printf("matrix: %zu cells (%zu to run, %zu skipped), %d repetition(s) each, interleaved; seed %llu\n", cells.size(), runnable,
                  cells.size() - runnable, o.repetitions, (unsigned long long)o.seed);
      for (const auto& c : cells)
        std::printf("  %-40s %s\n", c["id"].get<std::string>().c_str(),
                    c["status"] == "skipped" ? ("skipped: " + c["reason"].get<std::string>()).c_str() : "");
      std::printf("%zu repetition runs to do, estimated %s (measured times of this file where it has them, else %s)\n", tasks.size(),
                  duration(estimated).c_str(), "an assumed 450 events/s per thread for scalar and 3000 for the SIMD backends, plus 1.5 s per run");
      return;
    }

    // The runs' folder before the results file: a $TMPDIR that cannot hold it leaves no file.
    const TemporaryFolder runFolder("velobench-matrix");
    const std::filesystem::path& tmp = runFolder.path();
    results["cells"] = cells;
    writeJsonFile(o.out, results);
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    const std::string exe = selfExecutable();
    const bool tty = isatty(2);
    const auto t0 = std::chrono::steady_clock::now();
    double left = estimated;
    std::size_t done = 0;
    for (const Task& t : tasks) {
      const CellSpec& c = specs[t.cell];
      nlohmann::json& cell = results["cells"][t.cell];
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = done ? elapsed / double(done) * double(tasks.size() - done) : left;
      const int width = 24;
      const int filled = static_cast<int>(double(width) * double(done) / double(tasks.size()));
      std::fprintf(stderr, "%s[%s%s] %zu/%zu  round %d/%d  %-34s  %s left%s", tty ? "\r\033[K" : "", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done, tasks.size(), t.round + 1, o.repetitions, c.id().c_str(), duration(eta).c_str(),
                   tty ? "" : "\n");
      const std::string json = (tmp / "cell.json").string(), log = (tmp / "cell.log").string();
      std::vector<std::string> args = {exe,           "--geometry", common.geometryPath, "run",         "--input",  c.input,
                                       "--backend",   c.backend,    "--threads",         std::to_string(c.threads), "--candidates", std::to_string(c.candidates),
                                       "--processes", std::to_string(c.processes), "--bind", o.bind, "--source", c.source,
                                       "--preset",    o.preset,     "--gec",             o.gec,         "--repetitions", "1",
                                       "--tracker",   c.tracker,     "--pileup-mix", std::to_string(c.pileupMix),
                                       "--round",     std::to_string(t.round), "--cv-threshold", std::to_string(o.cvThreshold),
                                       "--frequency-threshold", std::to_string(o.frequencyThreshold), "--json", json};
      if (c.tracker == "simd") args.insert(args.end(), {"--search", c.search});
      if (!c.timeWindow.empty()) args.insert(args.end(), {"--time-window", c.timeWindow});
      if (o.timeResolution > 0) args.insert(args.end(), {"--time-resolution", std::to_string(o.timeResolution)});
      if (o.smt) args.push_back("--smt");
      if (!c.instrumentation) args.push_back("--no-instrumentation");
      if (o.events) args.insert(args.end(), {"--events", std::to_string(o.events)});
      if (o.minTime > 0) args.insert(args.end(), {"--min-time", std::to_string(o.minTime)});
      if (!cell["repetitions"].empty() || cell.contains("physics")) args.push_back("--no-physics");
      const auto r0 = std::chrono::steady_clock::now();
      const int status = runChild(args, log, &g_signal);
      const double runSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      if (status < 0 || g_signal) break;
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        cell["status"] = "failed";
        cell["reason"] = "velobench run " + std::string(WIFEXITED(status) ? "exited " + std::to_string(WEXITSTATUS(status)) : "was killed") + ": " + lastLine(log);
      } else {
        const nlohmann::json one = readResults(json);
        const nlohmann::json& measured = one["cells"][0];
        nlohmann::json rep = measured["repetitions"][0];
        rep["order"] = t.order;
        rep["run_seconds"] = runSeconds;
        cell["repetitions"].push_back(rep);
        std::sort(cell["repetitions"].begin(), cell["repetitions"].end(),
                  [](const nlohmann::json& a, const nlohmann::json& b) { return a["round"] < b["round"]; });
        for (const char* key : {"physics", "tracks", "occupancy"})
          if (measured.contains(key) && !cell.contains(key)) cell[key] = measured[key];
        cell["config"]["backend_flags"] = backendCompileFlags(*parseBackend(c.backend));
        // What the run itself says it tracked with (the asked values until then).
        for (const char* key : {"search", "time_window"})
          if (measured["config"].contains(key)) cell["config"][key] = measured["config"][key];
        cell["status"] = cell["repetitions"].size() == static_cast<std::size_t>(o.repetitions) ? "ok" : "partial";
        if (!results.contains("parameters") && one.contains("parameters")) results["parameters"] = one["parameters"];
        if (c.sample.empty() && !results["input"].contains("events") && one.contains("input")) results["input"] = one["input"];
        if (!c.sample.empty() && one.contains("input")) cell["input"] = one["input"];
        summariseCell(cell, {o.cvThreshold, o.frequencyThreshold});
      }
      writeJsonFile(o.out, results);
      ++done;
    }
    if (g_signal) {
      std::fprintf(stderr, "%sinterrupted: %zu of %zu repetition runs are in %s; resume with the same command and --resume\n", tty ? "\n" : "",
                   done, tasks.size(), o.out.c_str());
      common.exitCode = 128 + g_signal;
      return;
    }
    std::fprintf(stderr, "%s[%s] %zu/%zu done in %s\n", tty ? "\r\033[K" : "", std::string(24, '#').c_str(), done, tasks.size(),
                 duration(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()).c_str());

    // Speed-ups over scalar as ratios within each round (both measured minutes apart at most).
    for (auto& cell : results["cells"]) {
      if (cell["config"]["backend"] == "scalar" || cell["repetitions"].empty() || cell["config"]["tracker"] != "simd") continue;
      for (const auto& base : results["cells"]) {
        nlohmann::json a = cell["config"], b = base["config"];
        a.erase("backend"), b.erase("backend"), a.erase("backend_flags"), b.erase("backend_flags");
        if (base["config"]["backend"] != "scalar" || base["config"]["tracker"] != "simd" || a != b) continue;
        std::vector<double> ratios;
        nlohmann::json perRound = nlohmann::json::array();
        for (const auto& r : cell["repetitions"])
          for (const auto& s : base["repetitions"])
            if (r["round"] == s["round"] && s.value("events_per_s", 0.0) > 0) {
              ratios.push_back(r.value("events_per_s", 0.0) / s["events_per_s"].get<double>());
              perRound.push_back({{"round", r["round"]}, {"ratio", ratios.back()}});
            }
        if (!ratios.empty()) {
          const Distribution d = describe(ratios);
          cell["summary"]["speedup_vs_scalar"] = {{"median", d.median}, {"min", d.min}, {"max", d.max}, {"per_round", perRound}};
        }
      }
    }
    writeJsonFile(o.out, results);

    if (!o.kernels.empty()) {
      results["kernels"] = runKernelBenchmarks(machine, o.kernels, std::min(o.repetitions, 3));
      writeJsonFile(o.out, results);
    }
    if (!o.gbenchJson.empty()) writeJsonFile(o.gbenchJson, gbenchJson(results));

    // The summary: one line per cell.
    int idWidth = 40;
    for (const auto& cell : results["cells"]) idWidth = std::max(idWidth, static_cast<int>(cell["id"].get<std::string>().size()));
    std::printf("%-*s %10s %8s %7s %9s  %s\n", idWidth, "cell", "events/s", "min", "cv", "x scalar", "flags");
    for (const auto& cell : results["cells"]) {
      if (cell["status"] == "skipped" || cell["status"] == "failed") {
        std::printf("%-*s %s: %s\n", idWidth, cell["id"].get<std::string>().c_str(), cell["status"].get<std::string>().c_str(), cell.value("reason", "").c_str());
        continue;
      }
      const auto& s = cell["summary"];
      const std::string flags = joinList(cell["flags"].get<std::vector<std::string>>(), "; ");
      const std::string speedup = s.contains("speedup_vs_scalar") ? std::to_string(s["speedup_vs_scalar"]["median"].get<double>()).substr(0, 5) : "";
      std::printf("%-*s %10.1f %8.1f %6.2f%% %9s  %s\n", idWidth, cell["id"].get<std::string>().c_str(), s["median"].get<double>(), s["min"].get<double>(),
                  100 * s["cv"].get<double>(), speedup.c_str(), flags.c_str());
    }
    std::printf("results: %s\n", o.out.c_str());
    std::size_t failed = 0;
    for (const auto& cell : results["cells"]) failed += cell["status"] == "failed";
    if (failed)
      throw RunFailure("run failed: " + std::to_string(failed) + " of " + std::to_string(results["cells"].size()) + " cells failed (their reasons are above and in " +
                       o.out + "; the other cells are kept)");
  });
}

}  // namespace velobench::cli
