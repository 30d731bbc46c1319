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

// Each item parsed whole by `parse` (std::stoi, std::stof), or refused as not a number.
template <typename T, typename Parse>
std::vector<T> parseNumberList(const std::string& option, const std::string& text, Parse parse) {
  std::vector<T> out;
  for (const auto& item : splitList(text)) {
    std::size_t used = 0;
    T v{};
    try {
      v = parse(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size()) throw InputError(option + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(option + ": empty list");
  return out;
}

inline std::vector<int> parseIntList(const std::string& option, const std::string& text) {
  return parseNumberList<int>(option, text, [](const std::string& item, std::size_t* used) { return std::stoi(item, used); });
}
inline std::vector<float> parseFloatList(const std::string& option, const std::string& text) {
  return parseNumberList<float>(option, text, [](const std::string& item, std::size_t* used) { return std::stof(item, used); });
}

}  // namespace velobench::cli
