// velobench: import events, inspect them, validate trackers, run the throughput benchmark.
// Exit status: 0 done; 2 bad input or options (InputError); 3 a bug ("internal error"); 4 a run
// that failed with good input (RunFailure: a process of the group, failed cells of a matrix);
// 128 + N when stopped by signal N (the matrix: 130 for SIGINT, 143 for SIGTERM).
#include <cstdio>

#include "events/Error.h"
#include "harness/RunFailure.h"
#include "harness/cli/Commands.h"

int main(int argc, char** argv) {
  using namespace velobench;
  CLI::App app{"VeloBench: SIMD VELO-PIX track reconstruction benchmark and validation"};
  app.require_subcommand(1);
  cli::Common common;
  common.geometryPath = defaultDataPath("velo_geometry.bin");
  common.arguments.assign(argv + 1, argv + argc);
  app.add_option("--geometry", common.geometryPath, "VELO geometry file (Allen format)")->capture_default_str();
  cli::addImportCommand(app, common);
  cli::addInfoCommand(app, common);
  cli::addValidateCommand(app, common);
  cli::addRunCommand(app, common);
  cli::addTopologyCommand(app, common);
  cli::addParametersCommand(app, common);
  cli::addProbeCommand(app, common);
  cli::addMatrixCommand(app, common);
  cli::addKernelsCommand(app, common);
  cli::addReportCommand(app, common);
  // CLI11 converts some values with std::stoll and lets its exceptions through (a flag given
  // --no-physics=99999999999999999999, found by fuzz/OptionsFuzz.cpp): before the commands run,
  // every exception is the command line's fault.
  bool parsed = false;
  app.parse_complete_callback([&] { parsed = true; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "velobench: %s (see velobench --help)\n", e.what());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "velobench: %s\n", e.what());
    return 2;
  } catch (const RunFailure& e) {
    std::fprintf(stderr, "velobench: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    if (!parsed) {
      std::fprintf(stderr, "velobench: a value on the command line is out of range or malformed (%s) (see velobench --help)\n", e.what());
      return 2;
    }
    // Whatever a user can cause is an InputError (exit 2); anything else is a bug.
    std::fprintf(stderr, "velobench: internal error: %s (please report it with the command line)\n", e.what());
    return 3;
  }
  return common.exitCode;
}
