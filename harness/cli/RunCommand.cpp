// `velobench run`: the throughput benchmark, a first single-process version. Events are
// reconstructed repeatedly on T worker threads (oneTBB), each with its own buffers; the rate
// is taken over the middle 80% of the events processed, as in the paper.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "events/Error.h"
#include "events/EventFile.h"
#include "harness/Clock.h"
#include "harness/cli/Commands.h"
#include "harness/JsonOutput.h"
#include "harness/cli/PipelineOptions.h"

namespace velobench::cli {

void addRunCommand(CLI::App& app, Common& common) {
  struct Options {
    std::string input, json;
    int threads = 1;
    std::size_t events = 0;
    PipelineOptions pipeline;
  };
  auto opt = std::make_shared<Options>();
  opt->input = defaultDataPath("minbias.vpev");
  auto* cmd = app.add_subcommand("run", "Throughput benchmark of the full reconstruction");
  cmd->add_option("--input", opt->input, "Events (.vpev, .mdf, velopix .json or folder)")->capture_default_str()->check(CLI::ExistingPath);
  cmd->add_option("--threads,-t", opt->threads, "Worker threads")->capture_default_str()->check(CLI::Range(1, 4096));
  cmd->add_option("--events,-e", opt->events, "Events to process in all, cycling over the input (default: 20 x input, at least 2000)");
  cmd->add_option("--json", opt->json, "Write the result as JSON to this file");
  opt->pipeline.add(cmd, "0.07");
  cmd->callback([opt, &common] {
    SensorOffsetMap offsets;  // the frame the events were made in (EventFile.h)
    const auto all = loadEvents(opt->input, common.geometryPath, 0, &offsets);
    const auto geometry = VeloGeometry::load(common.geometryPath).withSensorOffsets(offsets);
    if (all.empty()) throwInputError(opt->input, "no events");
    std::vector<std::uint64_t> sps;
    for (const auto& ev : all) sps.push_back(ev.banks.superPixelCount());
    const GecConfig gecConfig = opt->pipeline.gecConfig();
    const GecResult gec = applyGec(sps, gecConfig);
    std::vector<const Event*> events;
    for (auto i : gec.kept) events.push_back(&all[i]);
    if (events.empty()) throwInputError(opt->input, "the global event cut leaves no events");
    if (opt->pipeline.hits == "mc")
      for (auto* ev : events)
        if (!ev->hasTruth) throwInputError(opt->input, "--hits mc needs events with MC clusters");
    const BackendChoice choice = opt->pipeline.chooseBackend();
    if (choice.fellBack() || !choice.note.empty()) std::fprintf(stderr, "velobench: %s\n", choice.note.c_str());
    const PipelineConfig config = opt->pipeline.pipelineConfig(choice.selected, opt->pipeline.candidates);
    const std::size_t total = opt->events ? opt->events : std::max<std::size_t>(2000, 20 * events.size());

    // Tracks in one pass over the events (the physics does not depend on repetition).
    std::uint64_t tracks = 0;
    {
      Reconstruction reco(geometry, config);
      for (auto* ev : events) {
        reco.run(*ev);
        tracks += reco.tracks().size();
      }
    }

    tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(opt->threads));
    tbb::task_arena arena(opt->threads);
    tbb::enumerable_thread_specific<Reconstruction> recos([&] { return Reconstruction(geometry, config); });
    tbb::enumerable_thread_specific<StageTicks> ticks;
    std::vector<std::uint64_t> done(total);
    // Warm-up: every thread's buffers grow to their size before timing starts.
    arena.execute([&] {
      tbb::parallel_for(std::size_t(0), events.size() * std::size_t(opt->threads), [&](std::size_t i) {
        recos.local().run(*events[i % events.size()]);
      });
    });
    const std::uint64_t start = __rdtsc();
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, total, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        auto& reco = recos.local();
        auto& t = ticks.local();
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          reco.run(*events[i % events.size()], &t);
          done[i] = __rdtsc();
        }
      });
    });
    std::sort(done.begin(), done.end());
    const double hz = tscHz();
    const std::size_t lo = total / 10, hi = total - total / 10 - 1;
    const double middleSeconds = double(done[hi] - done[lo]) / hz;
    const double eventsPerS = middleSeconds > 0 ? double(hi - lo) / middleSeconds : 0.0;
    const double wallSeconds = double(done.back() - start) / hz;
    StageTicks sum;
    for (const auto& t : ticks) sum += t;
    BankErrors errors;
    for (const auto& r : recos) errors += r.bankErrors();
    const auto sec = [&](std::uint64_t t) { return double(t) / hz; };

    std::printf("backend %s (requested %s), %d thread(s), N = %d, hits %s\n", backendName(choice.selected), backendName(choice.requested),
                opt->threads, config.candidates, opt->pipeline.hits.c_str());
    std::printf("events: %zu in the input, %zu after the GEC (%s), %zu processed in %.3f s\n", all.size(), events.size(),
                gecConfig.describe().c_str(), total, wallSeconds);
    std::printf("throughput: %.1f events/s (middle 80%% of events)\n", eventsPerS);
    std::printf("tracks: %llu in one pass over the %zu events\n", (unsigned long long)tracks, events.size());
    std::printf("stage time, summed over threads (s): preparation %.3f, seeding %.3f, extending %.3f, merging %.3f, fit %.3f\n",
                sec(sum.preparation), sec(sum.seeding), sec(sum.extending), sec(sum.merging), sec(sum.fit));
    if (errors.total()) std::printf("bank errors: %llu\n", (unsigned long long)errors.total());
    if (!opt->json.empty()) {
      nlohmann::json j;
      j["events_per_s"] = eventsPerS;
      j["backend"] = backendName(choice.selected);
      j["backend_requested"] = backendName(choice.requested);
      j["backend_note"] = choice.note;
      j["backend_flags"] = backendCompileFlags(choice.selected);
      j["scalar_autovectorised"] = scalarAutoVectorised();
      j["threads"] = opt->threads;
      j["candidates"] = config.candidates;
      j["events"] = total;
      j["input_events"] = all.size();
      j["events_after_gec"] = events.size();
      j["gec"] = gecConfig.describe();
      j["tracks"] = tracks;
      j["wall_seconds"] = wallSeconds;
      j["stage_seconds"] = {{"preparation", sec(sum.preparation)},
                            {"seeding", sec(sum.seeding)},
                            {"extending", sec(sum.extending)},
                            {"merging", sec(sum.merging)},
                            {"fit", sec(sum.fit)}};
      j["bank_errors"] = errors.total();
      j["parameters"] = opt->pipeline.parametersJson();
      j["input"] = opt->input;
      writeJsonFile(opt->json, j);
    }
  });
}

}  // namespace velobench::cli
