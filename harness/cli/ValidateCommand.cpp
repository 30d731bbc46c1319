#include <cstdio>
#include <algorithm>
#include <set>
#include <sstream>

#include "events/Error.h"
#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "events/SimulatedTimes.h"
#include "validation/LossBreakdown.h"
#include "validation/TruthSelection.h"
#include "validation/Validation.h"
#include "harness/cli/Commands.h"
#include "harness/cli/FiniteRange.h"
#include "harness/cli/ListOption.h"
#include "events/ByteReader.h"
#include "kernels/CandidateCounts.h"
#include "harness/ResultsWriter.h"
#include "harness/cli/PipelineOptions.h"

namespace velobench::cli {

namespace {
// Perfect tracks from the truth: the clusters of every reconstructible particle, once for
// each distinct cluster set (particles that left the very same clusters give one track).
std::vector<std::vector<std::int32_t>> truthTracks(const Truth& truth) {
  std::set<std::vector<std::int32_t>> seen;
  std::vector<std::vector<std::int32_t>> tracks;
  for (const auto& p : truth.particles) {
    if (!isReconstructible(p)) continue;
    std::vector<std::int32_t> t(p.clusters.begin(), p.clusters.end());
    std::vector<std::int32_t> key = t;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second) tracks.push_back(std::move(t));
  }
  return tracks;
}

// Time windows in ns: 0 (none) or positive, finite.
std::vector<float> parseWindowList(const std::string& s) {
  std::vector<float> out = parseFloatList("--scan-time-window", s);
  for (float v : out)
    if (!(v >= 0.f && v < 1e6f)) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", v);
      throw InputError(std::string("--scan-time-window: ") + text + " ns is not a window (0 for none, or positive)");
    }
  return out;
}

std::vector<int> parseList(const std::string& s) {
  std::vector<int> out = parseIntList("--scan-candidates", s);
  for (int n : out)
    if (!isCompiledCandidateCount(n))
      throw InputError("--scan-candidates: N = " + std::to_string(n) + " is not compiled in (" + candidateCountList() + ")");
  return out;
}
}  // namespace

void addValidateCommand(CLI::App& app, Common& common) {
  struct Options {
    std::string input, json, dump, scan, scanTime, simulateTimes;
    SimulatedTimes simulated;
    std::size_t maxEvents = 0;
    int truthMinHits = 0, wholeTruthMinHits = 0;
    bool explain = false;
    PipelineOptions pipeline;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("validate", "Physics performance against Monte-Carlo truth (paper tables 2-4)");
  cmd->add_option("--input", opt->input, "Events with truth (.vpev, velopix .json or folder)")->required()->check(CLI::ExistingPath);
  cmd->add_option("--json", opt->json, "Write the figures as JSON to this file");
  cmd->add_option("--dump-tracks", opt->dump, "Write every event's tracks as lists of input cluster indices (JSON)");
  cmd->add_option("--scan-candidates", opt->scan, "Comma-separated N values: efficiencies and fake rate against N");
  cmd->add_option("--scan-time-window", opt->scanTime,
                  "Comma-separated time windows (ns, 0: none): efficiencies and fake rates against the window (events with hit times)");
  cmd->add_flag("--explain", opt->explain, "Also sort the clones, missed particles, lost last hits and fakes by cause");
  cmd->add_option("--max-events", opt->maxEvents, "Validate at most this many events (0: all)")->check(CLI::Range(0.0, 1e9));
  cmd->add_option("--truth-min-hits", opt->truthMinHits,
                  "Validate against only the particles of at least this many clusters on as many modules, as the Upgrade 2 sample "
                  "lists them (4), and match the fakes against the whole truth too (every particle, or --whole-truth-min-hits): real particles "
                  "or random combinations (0: every particle)")
      ->check(CLI::Range(0, kNumModules));
  cmd->add_option("--whole-truth-min-hits", opt->wholeTruthMinHits,
                  "With --truth-min-hits: match the fakes against the particles of at least this many clusters on as many modules "
                  "instead of every particle (0), so that a sample listing only some can be compared with one listing all in the same "
                  "terms (Upgrade 2: --truth-min-hits 5 --whole-truth-min-hits 4)")
      ->check(CLI::Range(0, kNumModules));
  cmd->add_option("--simulate-times", opt->simulateTimes,
                  "Give events without hit times times from their truth (events/SimulatedTimes.h): every particle its own (particle), a "
                  "collision's particles one (collision), or the crossing's one (crossing); each cluster that time plus its flight, then digitised "
                  "again, before any --pileup-mix: the 4D tracking where the truth lists every particle")
      ->check(CLI::IsMember({"particle", "collision", "crossing"}));
  cmd->add_option("--simulate-times-sigma", opt->simulated.sigma, "With --simulate-times: the spread of the times, ns (the Upgrade 2 particles': 0.22)")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1e3));
  cmd->add_option("--simulate-times-seed", opt->simulated.seed, "With --simulate-times: the seed of the times (each event's depend on it and the event alone)")
      ->capture_default_str();
  opt->pipeline.add(cmd, "", true);
  cmd->callback([opt, &common] {
    for (const auto& [name, value] : {std::pair<const char*, const std::string*>{"--scan-candidates", &opt->scan}, {"--scan-time-window", &opt->scanTime}})
      if (!value->empty() && (!opt->json.empty() || !opt->dump.empty()))
        throwInputError(name, "prints a table and writes no JSON: drop --json and --dump-tracks, or the scan");
    if (!opt->scan.empty() && !opt->scanTime.empty()) throwInputError("--scan-time-window", "one scan at a time: drop --scan-candidates");
    const std::vector<float> windows = opt->scanTime.empty() ? std::vector<float>{} : parseWindowList(opt->scanTime);
    const std::vector<int> scanNs = opt->scan.empty() ? std::vector<int>{} : parseList(opt->scan);
    if (!windows.empty() && opt->pipeline.tracker != "simd") throwInputError("--scan-time-window", "scans the SIMD tracker's time window; --tracker is " + opt->pipeline.tracker);
    if (opt->pipeline.tracker == "truth" && opt->explain) throwInputError("--explain", "explains the losses of a tracker; the truth tracker has none");
    if (opt->wholeTruthMinHits > 0 && !(opt->truthMinHits > opt->wholeTruthMinHits))
      throwInputError("--whole-truth-min-hits", "cuts the whole truth the fakes are matched against, and needs a --truth-min-hits above it (" +
                                                    std::to_string(opt->truthMinHits) + " is not above " + std::to_string(opt->wholeTruthMinHits) + ")");
    checkOutputsWritable({{"--json", opt->json}, {"--dump-tracks", opt->dump}});
    if (opt->json == "-" || opt->dump == "-") reserveStdoutForData();
    SensorOffsetMap offsets;  // the frame the events were made in (EventFile.h)
    std::string note;
    auto events = loadEvents(opt->input, common.geometryPath, opt->maxEvents, &offsets, &note);
    printInputNote(note);
    const auto geometry = VeloGeometry::load(common.geometryPath).withSensorOffsets(offsets);
    for (const auto& ev : events)
      if (!ev.hasTruth) throwInputError(opt->input, "event " + std::to_string(ev.number) + " has no Monte-Carlo truth to validate against");
    if (!opt->simulateTimes.empty()) {
      parseSimulatedTimesModel(opt->simulateTimes, &opt->simulated.model);
      for (const auto& ev : events)
        if (ev.banks.hasTimes() || !ev.truth.clusters.t.empty())
          throwInputError(opt->input, "--simulate-times: event " + std::to_string(ev.number) + " has hit times of its own (the Upgrade 2 sample's)");
      const Digitiser digitiser(geometry);
      double groups = 0;
      for (auto& ev : events) groups += simulateHitTimes(ev, opt->simulated, digitiser);
      std::printf("simulated hit times: %s model, sigma %.3g ns, seed %llu", simulatedTimesModelName(opt->simulated.model), double(opt->simulated.sigma),
                  static_cast<unsigned long long>(opt->simulated.seed));
      if (opt->simulated.model == SimulatedTimesModel::Collision) std::printf(", %.2f collisions per event", events.empty() ? 0.0 : groups / double(events.size()));
      std::printf("\n");
    }
    events = mixPileupChecked(std::move(events), opt->pipeline.pileupMix, opt->input);
    opt->pipeline.checkTimeResolution(opt->input, std::all_of(events.begin(), events.end(), [](const Event& ev) { return ev.banks.hasTimes(); }));
    smearSuperPixelTimes(events, opt->pipeline.timeResolution);
    std::vector<std::uint64_t> sps;
    for (const auto& ev : events) sps.push_back(ev.banks.superPixelCount());
    const GecConfig gec = opt->pipeline.gecConfig();
    const GecResult kept = applyGec(sps, gec);
    std::printf("global event cut: %s (%zu of %zu events tracked)\n", gec.mode == GecConfig::Mode::Off ? "off (every event is tracked)" : gec.describe().c_str(),
                kept.kept.size(), events.size());
    if (opt->pipeline.hits == "raw")
      for (const auto& ev : events)
        if (ev.truth.pixelLinks.empty())
          throwInputError(opt->input, "--hits raw needs digitised events with pixel truth links; use --hits mc");
    const BackendChoice choice = opt->pipeline.chooseBackend();

    // The truth validated against; with --truth-min-hits each event's is its particlesOfAtLeast
    // and its own the whole list the fakes are matched against too.
    std::vector<Truth> listed, whole;
    if (opt->truthMinHits > 0)
      for (const auto& ev : events) listed.push_back(particlesOfAtLeast(ev.truth, opt->truthMinHits));
    if (opt->wholeTruthMinHits > 0)
      for (const auto& ev : events) whole.push_back(particlesOfAtLeast(ev.truth, opt->wholeTruthMinHits));
    auto listedTruth = [&](std::size_t i) -> const Truth& { return listed.empty() ? events[i].truth : listed[i]; };
    auto wholeTruth = [&](std::size_t i) { return listed.empty() ? nullptr : whole.empty() ? &events[i].truth : &whole[i]; };

    // A scan's column of the fake rate against the whole truth, where --truth-min-hits cut it.
    auto wholeTruthCell = [&](const ValidationResult& r) {
      char cell[16] = "";
      if (!listed.empty()) std::snprintf(cell, sizeof cell, " %8.2f", 100.0 * r.wholeTruthFakeRate());
      return std::string(cell);
    };

    LossAnalyser losses;
    auto validateWith = [&](int n, nlohmann::json* dump, float timeWindow = -1.f) {
      Validator validator;
      PipelineConfig config = opt->pipeline.pipelineConfig(choice.selected, n);
      if (timeWindow >= 0) config.params.timeWindow = timeWindow;
      Reconstruction reco(geometry, config);
      for (auto i : kept.kept) {
        const Event& ev = events[i];
        if (opt->pipeline.tracker == "truth") {
          const auto tracks = truthTracks(ev.truth);  // every particle's: a real particle the list leaves out is found too
          validator.addEvent(listedTruth(i), tracks, wholeTruth(i));
          if (dump) (*dump)["events"].push_back({{"event", ev.number}, {"tracks", tracks}});
        } else {
          reco.run(ev);
          const auto tracks = reco.trackMcClusters(ev.truth);
          validator.addEvent(listedTruth(i), tracks, wholeTruth(i));
          if (opt->explain) losses.addEvent(listedTruth(i), tracks);
          if (dump) (*dump)["events"].push_back({{"event", ev.number}, {"tracks", tracks}});
        }
      }
      return std::make_pair(validator.result(), reco.bankErrors().total());
    };

    if (!windows.empty()) {
      bool timed = false;
      for (const auto& ev : events) timed = timed || !ev.truth.clusters.t.empty();
      if (!timed) throwInputError(opt->input, "--scan-time-window: its events have no hit times (the Upgrade 2 sample has them)");
      std::printf("%8s %8s %8s %8s %8s %8s %8s %8s%s\n", "window", "Velo", "Long", "From B", "From D", "Strange", "fakes", "listed",
                  listed.empty() ? "" : "    whole");
      for (float w : windows) {
        const auto [r, errs] = validateWith(opt->pipeline.candidates, nullptr, w);
        std::printf("%8.3f", w);
        for (int c = 0; c < kNumCategories; ++c) std::printf(" %s", percentCell(r.cut[c], r.cut[c].efficiency(), 8).c_str());
        std::printf(" %8.2f %8.2f%s\n", 100.0 * r.fakeRate(), 100.0 * r.listedFakeRate(), wholeTruthCell(r).c_str());
      }
      std::printf("(window in ns; efficiencies 2 < eta < 5, not electrons; fakes: all tracks; listed: without the fakes made only of "
                  "clusters of no listed particle%s)\n", listed.empty() ? "" : "; whole: against the whole truth");
      return;
    }
    if (!scanNs.empty()) {
      std::printf("%4s %8s %8s %8s %8s %8s %8s%s\n", "N", "Velo", "Long", "From B", "From D", "Strange", "fakes", listed.empty() ? "" : "    whole");
      for (int n : scanNs) {
        const auto [r, errs] = validateWith(n, nullptr);
        std::printf("%4d", n);
        for (int c = 0; c < kNumCategories; ++c) std::printf(" %s", percentCell(r.cut[c], r.cut[c].efficiency(), 8).c_str());
        std::printf(" %8.2f%s\n", 100.0 * r.fakeRate(), wholeTruthCell(r).c_str());
      }
      if (!listed.empty()) std::printf("(whole: the fake rate against the whole truth)\n");
      return;
    }
    nlohmann::json dump;
    dump["input"] = opt->input;
    dump["events"] = nlohmann::json::array();
    const auto [result, bankErrors] = validateWith(opt->pipeline.candidates, opt->dump.empty() ? nullptr : &dump);
    if (opt->pipeline.tracker == "simd")
      std::printf("tracker simd: backend %s%s%s, N = %d, hits %s\n", backendName(choice.selected), choice.note.empty() ? "" : " - ",
                  choice.note.c_str(), opt->pipeline.candidates, opt->pipeline.hits.c_str());
    else if (opt->pipeline.tracker != "truth")
      std::printf("tracker %s: the Search by Pair baseline (scalar), hits %s\n", opt->pipeline.tracker.c_str(), opt->pipeline.hits.c_str());
    else
      std::printf("tracker truth: perfect tracks from the Monte-Carlo truth\n");
    std::printf("%s", toText(result).c_str());
    if (opt->explain) std::printf("\n%s", toText(losses.result()).c_str());
    std::vector<std::pair<std::string, nlohmann::json>> outputs;
    if (!opt->json.empty()) {
      nlohmann::json j = toJson(result);
      j["tracker"] = opt->pipeline.tracker;
      j["input"] = opt->input;
      j["gec"] = gec.describe();
      j["events_input"] = events.size();
      j["pileup_mix"] = opt->pipeline.pileupMix;
      j["truth_min_hits"] = opt->truthMinHits;
      j["whole_truth_min_hits"] = opt->wholeTruthMinHits;
      if (!opt->simulateTimes.empty())
        j["simulated_times"] = {{"model", opt->simulateTimes}, {"sigma", opt->simulated.sigma}, {"seed", opt->simulated.seed}};
      if (opt->pipeline.tracker != "truth") {
        j["backend"] = backendName(choice.selected);
        j["backend_requested"] = backendName(choice.requested);
        j["candidates"] = opt->pipeline.candidates;
        j["parameters"] = opt->pipeline.parametersJson();
        j["bank_errors"] = bankErrors;
        if (opt->explain) j["losses"] = toJson(losses.result());
      }
      outputs.push_back({opt->json, j});
    }
    if (!opt->dump.empty()) outputs.push_back({opt->dump, dump});
    writeJsonFiles(outputs);
  });
}

}  // namespace velobench::cli
