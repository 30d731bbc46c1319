// The results-file reader on arbitrary text, then what matrix --resume and summariseCell read of
// what it accepts: whatever passes the reader must be safe to read back.
// Seeds: a committed matrix (tests/analysis/data/small-matrix.json) and trimmed run files.
#include <cstddef>
#include <cstdint>
#include <string>

#include "events/Error.h"
#include "harness/CellResult.h"
#include "harness/ResultsFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace velobench;
  try {
    nlohmann::json j = parseResults(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (j["kind"] == "matrix") {
      const auto& m = j["matrix"];
      // As matrix --resume compares them with the options it runs with (value() and dump()).
      for (const auto& [key, value] : m["options"].items()) (void)(m["options"].value(key, nlohmann::json()).dump() == value.dump());
      (void)m.value("seed", std::uint64_t(0));
      (void)m.value("binary_checksum", "");
    }
    if (j.contains("cells"))
      for (auto& cell : j["cells"]) {
        (void)cell.value("id", "");
        for (const auto& rep : cell["repetitions"]) (void)rep.value("round", -1), (void)rep.value("run_seconds", 0.0);
        if (cell.contains("config") && cell["config"].contains("threads")) (void)cell["config"]["threads"].get<int>();
        summariseCell(cell, FlagThresholds{});
      }
  } catch (const InputError&) {
  }
  return 0;
}
