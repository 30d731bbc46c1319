#pragma once
// Results files: JSON written through a temporary name and a rename, never half-written ("-" is
// standard output; events/ByteReader.h has the rules).
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "events/ByteReader.h"

namespace velobench {

inline std::vector<std::uint8_t> jsonBytes(const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  return {text.begin(), text.end()};
}

inline void writeJsonFile(const std::string& path, const nlohmann::json& j) { writeFileAtomically(path, jsonBytes(j)); }

// Several JSON outputs, all or nothing (empty paths skipped).
inline void writeJsonFiles(const std::vector<std::pair<std::string, nlohmann::json>>& outputs) {
  std::vector<PendingOutput> pending;
  for (const auto& [path, j] : outputs)
    if (!path.empty()) pending.push_back({path, jsonBytes(j)});
  writeFilesAtomically(pending);
}

}  // namespace velobench
