#pragma once
// Results files (results/README.md, results/schema/results.schema.json): one JSON document per
// run or matrix, with a schema name and version; written through a temporary name and a rename,
// so a reader never sees half a file and an interrupted matrix keeps every repetition it wrote.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace velobench {

inline constexpr const char* kResultsSchema = "velobench-results";
inline constexpr int kResultsSchemaVersion = 1;

// The header every results file starts with: schema, version, kind ("run", "matrix",
// "kernels"), creation time (UTC, ISO 8601) and the command line.
nlohmann::json newResults(const std::string& kind, const std::vector<std::string>& command);
// InputError if the file is not JSON, not a results file or of another schema version.
nlohmann::json readResults(const std::string& path);
// Written with writeJsonFile (harness/ResultsWriter.h).

}  // namespace velobench
