#include <cstdio>
#include <filesystem>

#include "events/Error.h"
#include "events/EventFile.h"
#include "harness/cli/Commands.h"

namespace velobench::cli {

void addImportCommand(CLI::App& app, Common& common) {
  struct Options {
    std::string format;
    std::string output;
    std::vector<std::string> inputs;
    std::size_t maxEvents = 0;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("import", "Convert velopix JSON events (digitised) or MDF raw events to a .vpev file");
  cmd->add_option("--format", opt->format, "Input format")->required()->check(CLI::IsMember({"velopix-json", "mdf"}));
  cmd->add_option("-o,--output", opt->output, "Output .vpev file")->required();
  cmd->add_option("--max-events", opt->maxEvents, "Stop after this many events (0: all)");
  cmd->add_option("inputs", opt->inputs, "Input files or folders")->required()->check(CLI::ExistingPath);
  cmd->callback([opt, &common] {
    EventFileWriter writer(opt->output);
    const bool isMdf = opt->format == "mdf";
    for (const auto& in : opt->inputs) {
      if (isMdf && std::filesystem::is_directory(in)) throwInputError(in, "--format mdf takes MDF files, not folders");
      if (!isMdf && !std::filesystem::is_directory(in) && std::filesystem::path(in).extension() != ".json")
        throwInputError(in, "--format velopix-json takes .json files or folders of them");
      if (isMdf && std::filesystem::path(in).extension() != ".mdf") throwInputError(in, "--format mdf takes .mdf files");
    }
    std::size_t truth = 0;
    auto add = [&](std::vector<Event> events) {
      for (auto& ev : events) {
        ev.number = writer.eventCount();
        truth += ev.hasTruth;
        writer.add(ev);
      }
    };
    if (isMdf) {
      for (const auto& in : opt->inputs) {
        const std::size_t left = opt->maxEvents ? opt->maxEvents - writer.eventCount() : 0;
        if (opt->maxEvents && left == 0) break;
        add(loadEvents(in, common.geometryPath, left));
      }
    } else {
      // One import of every input: one fit of the sensor offsets of the frame they were made in.
      SensorOffsetMap offsets;
      add(importVelopixEvents(opt->inputs, common.geometryPath, opt->maxEvents, offsets));
      writer.setSensorOffsets(offsets);
    }
    writer.finish();
    std::printf("wrote %zu events (%zu with truth) to %s\n", writer.eventCount(), truth, opt->output.c_str());
  });
}

}  // namespace velobench::cli
