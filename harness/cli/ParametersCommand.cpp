// `velobench parameters`: every tracking parameter with its default, unit and meaning, and the
// presets, from the one list in reco/TrackingParameters.h. --markdown prints the README's table
// (tests/harness/readme_test.sh holds the README to it); --json is for tools.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "harness/cli/Commands.h"
#include "reco/TrackingParameters.h"

namespace velobench::cli {

void addParametersCommand(CLI::App& app, Common&) {
  struct Options {
    bool json = false, markdown = false;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("parameters", "List the tracking parameters: option, default, unit, meaning, and the presets");
  cmd->add_flag("--json", opt->json, "As JSON");
  cmd->add_flag("--markdown", opt->markdown, "As the README's Markdown table");
  cmd->callback([opt] {
    const auto& list = trackingParameterList();
    const auto presets = trackingPresetNames();
    if (opt->json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& info : list) {
        nlohmann::json row{{"key", info.key}, {"option", info.option()}, {"unit", info.unit}, {"meaning", info.meaning}};
        for (const auto& name : presets) row["presets"][name] = info.valueText(trackingPreset(name));
        j.push_back(row);
      }
      std::printf("%s\n", j.dump(2).c_str());
      return;
    }
    if (opt->markdown) {
      std::printf("| option | default | paper | unit | meaning |\n| --- | --- | --- | --- | --- |\n");
      for (const auto& info : list)
        std::printf("| `%s` | %s | %s | %s | %s |\n", info.option().c_str(), info.valueText(trackingPreset("default")).c_str(),
                    info.valueText(trackingPreset("paper")).c_str(), info.unit, info.meaning);
      return;
    }
    std::printf("%-30s %8s %8s %-7s %s\n", "option", "default", "paper", "unit", "meaning");
    for (const auto& info : list)
      std::printf("%-30s %8s %8s %-7s %s\n", info.option().c_str(), info.valueText(trackingPreset("default")).c_str(),
                  info.valueText(trackingPreset("paper")).c_str(), info.unit, info.meaning);
  });
}

}  // namespace velobench::cli
