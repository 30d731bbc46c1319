#include "harness/ResultsFile.h"

#include <ctime>
#include <fstream>
#include <sstream>

#include "events/Error.h"

namespace velobench {

nlohmann::json newResults(const std::string& kind, const std::vector<std::string>& command) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"schema", kResultsSchema}, {"schema_version", kResultsSchemaVersion}, {"kind", kind}, {"created", stamp}, {"command", command}};
}

nlohmann::json readResults(const std::string& path) {
  std::ifstream in(path);
  if (!in) throwInputError(path, "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throwInputError(path, "not a JSON object");
  if (j.value("schema", "") != kResultsSchema) throwInputError(path, "not a VeloBench results file (no \"schema\": \"velobench-results\")");
  const int version = j.value("schema_version", -1);
  if (version != kResultsSchemaVersion)
    throwInputError(path, "results schema version " + std::to_string(version) + ", this velobench reads version " +
                              std::to_string(kResultsSchemaVersion));
  return j;
}

}  // namespace velobench
