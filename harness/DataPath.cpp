#include "harness/DataPath.h"

#include <cstdlib>
#include <filesystem>

namespace velobench {
std::string defaultDataPath(const std::string& file) {
  if (const char* env = std::getenv("VELOBENCH_DATA")) return (std::filesystem::path(env) / file).string();
  return (std::filesystem::path(VELOBENCH_DATA_DIR) / file).string();
}
}  // namespace velobench
