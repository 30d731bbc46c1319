// The options of `velobench run` (the cell options every matrix passes on) on arbitrary
// arguments, one per line of the input, through everything derived from them: placement on a
// two-socket machine, the feed, counters, backend choice, GEC, tracking parameters, the cell's
// id and configuration; then every argument as a comma-separated integer list (the matrix's
// --threads, --candidates, --processes). A refusal is a CLI11 parse error or an InputError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "events/Error.h"
#include "harness/cli/ListOption.h"
#include "harness/cli/RunOptions.h"
#include "topology/Topology.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace velobench;
  static const MachineTopology machine = MachineTopology::fromSynthetic("pack:2 [numa] l3:2 core:4 pu:2");
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  args.push_back(current);
  for (const auto& a : args) try {
      (void)cli::parseIntList("--threads", a);
    } catch (const InputError&) {
    }

  // Built once (a hundred options): each input starts from the defaults and a cleared parse.
  static cli::RunOptions o;
  static CLI::App& app = []() -> CLI::App& {
    static CLI::App a{"fuzz"};
    o.add(&a);
    return a;
  }();
  static const cli::RunOptions defaults = o;
  o = defaults;
  app.clear();
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    try {
      app.parse(reversed);
    } catch (const std::logic_error&) {  // std::stoll's inside CLI11: main says exit 2 for any before the command runs
      return 0;
    }
    const Placement plan = planPlacement(machine, o.placementRequest());
    if (plan.processes.empty()) __builtin_trap();
    (void)o.feedMode();
    (void)o.counterNames();
    const BackendChoice choice = o.pipeline.chooseBackend();
    (void)o.pipeline.gecConfig();
    (void)o.pipeline.pipelineConfig(choice.selected, o.pipeline.candidates);
    (void)o.cellId(choice.selected);
    (void)o.configJson(choice).dump();
    for (double perEvent : {0.0, 1e-9, 3e-4, 1e9}) (void)o.eventsPerProcess(100, perEvent);
  } catch (const CLI::Error&) {
  } catch (const InputError&) {
  }
  return 0;
}
