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
// InputError if the file is not JSON, not a results file, of another schema version, or if a
// field this program reads back (matrix --resume, the matrix reading its runs) has the wrong
// type or an impossible value; the message names the file and the field (cells[2].config.threads).
nlohmann::json readResults(const std::string& path);
nlohmann::json parseResults(const std::string& text, const std::string& nameForErrors);
// Written with writeJsonFile (harness/ResultsWriter.h).

}  // namespace velobench
