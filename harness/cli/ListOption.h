#pragma once
// Comma-separated option values ("1,2", "scalar,avx2"), refused with the option's name.
#include <sstream>
#include <string>
#include <vector>

#include "events/Error.h"

namespace velobench::cli {

inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

inline std::string joinList(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out.append(separator);
    out.append(item);
  }
  return out;
}

inline std::vector<int> parseIntList(const std::string& option, const std::string& text) {
  std::vector<int> out;
  for (const auto& item : splitList(text)) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) throw InputError(option + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(option + ": empty list");
  return out;
}

}  // namespace velobench::cli
