#include <cstdio>
#include <filesystem>

#include "events/Error.h"
#include "events/EventFile.h"
#include "events/MdfReader.h"
#include "events/ByteReader.h"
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
  cmd->add_option("--max-events", opt->maxEvents, "Stop after this many events (0: all)")->check(CLI::Range(0.0, 1e9));
  cmd->add_option("inputs", opt->inputs, "Input files or folders")->required()->check(CLI::ExistingPath);
  cmd->callback([opt, &common] {
    // An output that is also an input would be replaced while (or before) it is read.
    for (const auto& in : opt->inputs) {
      std::error_code ec;
      if (opt->output != "-" && std::filesystem::exists(opt->output) && std::filesystem::equivalent(in, opt->output, ec))
        throwInputError(opt->output, "is also an input: write the import elsewhere");
      if (opt->output != "-" && std::filesystem::is_directory(in) &&
          std::filesystem::weakly_canonical(opt->output, ec).string().rfind(std::filesystem::weakly_canonical(in, ec).string() + "/", 0) == 0 &&
          std::filesystem::path(opt->output).extension() == ".json")
        throwInputError(opt->output, "is inside the input folder it would be read from");
    }
    checkOutputsWritable({{"--output", opt->output}});
    if (opt->output == "-") reserveStdoutForData();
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
        const MdfReader mdf(in);  // refuses damaged events: their checksums
        if (mdf.eventCount() == 0) throwInputError(in, "holds no MDF event");
        if (mdf.eventsWithoutChecksum())
          std::fprintf(stderr, "velobench: %s: %zu of %zu events carry no checksum and were read unverified\n", in.c_str(), mdf.eventsWithoutChecksum(),
                       mdf.eventCount());
        add(loadEvents(in, common.geometryPath, left));
      }
    } else {
      // One import of every input: one fit of the sensor offsets of the frame they were made in.
      SensorOffsetMap offsets;
      std::string note;
      add(importVelopixEvents(opt->inputs, common.geometryPath, opt->maxEvents, offsets, &note));
      printInputNote(note);
      writer.setSensorOffsets(offsets);
    }
    writer.finish();
    std::printf("wrote %zu events (%zu with truth) to %s\n", writer.eventCount(), truth, opt->output.c_str());
  });
}

}  // namespace velobench::cli
