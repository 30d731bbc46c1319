// `velobench report`: the HTML report and the machine comparison of analysis/report.py (Python,
// Debian's interpreter), run on the results files given.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "events/Error.h"
#include "harness/cli/Commands.h"

namespace velobench::cli {

namespace {
std::string analysisDir() {
  if (const char* env = std::getenv("VELOBENCH_ANALYSIS")) return env;
  return VELOBENCH_SOURCE_DIR "/analysis";
}
}  // namespace

void addReportCommand(CLI::App& app, Common&) {
  struct Options {
    std::vector<std::string> files, compare;
    std::string out;
    double failIfSlower = -1;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("report", "HTML report of results files (analysis/report.py); --compare A B prints the ratios");
  cmd->add_option("files", opt->files, "Results files")->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "Folder for index.html and the figures (PNG, SVG)");
  cmd->add_option("--compare", opt->compare, "A B: the terminal table of B against A")->expected(2)->check(CLI::ExistingFile);
  cmd->add_option("--fail-if-slower", opt->failIfSlower, "With --compare: exit 1 when B is slower than A by more than PCT% beyond both files' spread");
  cmd->callback([opt] {
    const std::string script = analysisDir() + "/report.py";
    if (!std::filesystem::exists(script)) throwInputError(script, "the analysis scripts are not there (set VELOBENCH_ANALYSIS)");
    std::vector<std::string> args = {"/usr/bin/python3", script};
    if (!opt->compare.empty()) {
      args.insert(args.end(), {"--compare", opt->compare[0], opt->compare[1]});
      if (opt->failIfSlower >= 0) args.insert(args.end(), {"--fail-if-slower", std::to_string(opt->failIfSlower)});
    } else {
      if (opt->files.empty() || opt->out.empty()) throwInputError("report", "give RESULTS.json... and -o DIR (or --compare A B)");
      args.insert(args.end(), opt->files.begin(), opt->files.end());
      args.insert(args.end(), {"-o", opt->out});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    throwInputError("/usr/bin/python3", "cannot be run (scripts/install-deps installs it)");
  });
}

}  // namespace velobench::cli
