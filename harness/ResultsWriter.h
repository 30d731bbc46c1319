#pragma once
// Results files: JSON written through a temporary name and a rename, never half-written.
#include <nlohmann/json.hpp>
#include <string>

#include "events/ByteReader.h"

namespace velobench {

inline void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  writeFileAtomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace velobench
