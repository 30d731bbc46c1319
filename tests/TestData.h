#pragma once
// Paths of the bundled data (data/) and of the large shared samples (../shared), which tests
// that need them look for and skip without.
#include <filesystem>
#include <string>

namespace velobench::test {

inline std::string dataPath(const std::string& file) { return std::string(VELOBENCH_SOURCE_DIR) + "/data/" + file; }
inline std::string sharedPath(const std::string& file) { return std::string(VELOBENCH_SOURCE_DIR) + "/../shared/data/" + file; }
inline bool haveShared(const std::string& file) { return std::filesystem::exists(sharedPath(file)); }
inline std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("velobench-test-" + name)).string();
}

}  // namespace velobench::test
