// `velobench run`: the throughput benchmark of one configuration, a first single-process version
// (harness/EventSource.h, harness/ThroughputRun.h, harness/Statistics.h do the work).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "events/Error.h"
#include "events/EventFile.h"
#include "harness/Clock.h"
#include "harness/EventSource.h"
#include "harness/ThroughputRun.h"
#include "harness/cli/Commands.h"
#include "harness/ResultsWriter.h"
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
    const GecConfig gecConfig = opt->pipeline.gecConfig();
    const EventSource source(opt->input, common.geometryPath, gecConfig);
    if (opt->pipeline.hits == "mc" && !source.allHaveTruth()) throwInputError(opt->input, "--hits mc needs events with MC clusters");
    const BackendChoice choice = opt->pipeline.chooseBackend();
    if (choice.fellBack() || !choice.note.empty()) std::fprintf(stderr, "velobench: %s\n", choice.note.c_str());
    const PipelineConfig config = opt->pipeline.pipelineConfig(choice.selected, opt->pipeline.candidates);
    const std::size_t total = opt->events ? opt->events : std::max<std::size_t>(2000, 20 * source.size());

    // Tracks in one pass over the events (the physics does not depend on repetition).
    std::uint64_t tracks = 0;
    {
      Reconstruction reco(source.geometry(), config);
      for (std::size_t i = 0; i < source.size(); ++i) {
        reco.run(source[i]);
        tracks += reco.tracks().size();
      }
    }
    const ThroughputResult run = runThroughput(source, config, opt->threads, total);
    const auto sec = [&](std::uint64_t t) { return double(t) / tscHz(); };
    const StageTicks& sum = run.stages;

    std::printf("backend %s (requested %s), %d thread(s), N = %d, hits %s, preset %s\n", backendName(choice.selected),
                backendName(choice.requested), opt->threads, config.candidates, opt->pipeline.hits.c_str(), opt->pipeline.preset.c_str());
    std::printf("events: %zu in the input, %zu after the GEC (%s), %zu processed in %.3f s\n", source.inputEvents(), source.size(),
                gecConfig.describe().c_str(), total, run.wallSeconds);
    std::printf("throughput: %.1f events/s (middle 80%% of events)\n", run.rate.eventsPerSecond);
    std::printf("tracks: %llu in one pass over the %zu events\n", (unsigned long long)tracks, source.size());
    std::printf("stage time, summed over threads (s): preparation %.3f, seeding %.3f, extending %.3f, merging %.3f, fit %.3f\n",
                sec(sum.preparation), sec(sum.seeding), sec(sum.extending), sec(sum.merging), sec(sum.fit));
    if (run.bankErrors.total()) std::printf("bank errors: %llu\n", (unsigned long long)run.bankErrors.total());
    if (!opt->json.empty()) {
      nlohmann::json j;
      j["events_per_s"] = run.rate.eventsPerSecond;
      j["backend"] = backendName(choice.selected);
      j["backend_requested"] = backendName(choice.requested);
      j["backend_note"] = choice.note;
      j["backend_flags"] = backendCompileFlags(choice.selected);
      j["scalar_autovectorised"] = scalarAutoVectorised();
      j["threads"] = opt->threads;
      j["candidates"] = config.candidates;
      j["events"] = total;
      j["input_events"] = source.inputEvents();
      j["events_after_gec"] = source.size();
      j["gec"] = gecConfig.describe();
      j["tracks"] = tracks;
      j["wall_seconds"] = run.wallSeconds;
      j["stage_seconds"] = {{"preparation", sec(sum.preparation)},
                            {"seeding", sec(sum.seeding)},
                            {"extending", sec(sum.extending)},
                            {"merging", sec(sum.merging)},
                            {"fit", sec(sum.fit)}};
      j["bank_errors"] = run.bankErrors.total();
      j["parameters"] = opt->pipeline.parametersJson();
      j["input"] = opt->input;
      writeJsonFile(opt->json, j);
    }
  });
}

}  // namespace velobench::cli
