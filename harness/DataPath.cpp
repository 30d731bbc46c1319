// Where the bundled data is: VELOBENCH_DATA, else the data/ folder of the source tree built from.
#include <cstdlib>
#include <filesystem>

#include "harness/Commands.h"

namespace velobench::cli {
std::string defaultDataPath(const std::string& file) {
  if (const char* env = std::getenv("VELOBENCH_DATA")) return (std::filesystem::path(env) / file).string();
  return (std::filesystem::path(VELOBENCH_DATA_DIR) / file).string();
}
}  // namespace velobench::cli
