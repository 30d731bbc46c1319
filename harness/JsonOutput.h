#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "events/ByteReader.h"

namespace velobench::cli {

// Writes JSON through a temporary file and a rename: never a half-written result.
inline void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  writeFileAtomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace velobench::cli
