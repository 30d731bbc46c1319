#pragma once
// Paths of the bundled data (data/) and of the large shared samples (../shared), which tests
// that need them look for and skip without.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "events/Error.h"
#include "harness/TemporaryFolder.h"

namespace velobench::test {

inline std::string dataPath(const std::string& file) { return std::string(VELOBENCH_SOURCE_DIR) + "/data/" + file; }
// The small files committed beside the tests (older file versions, a cut Upgrade 2 event).
inline std::string testFilePath(const std::string& file) { return std::string(VELOBENCH_SOURCE_DIR) + "/tests/events/data/" + file; }
inline std::string sharedPath(const std::string& file) { return std::string(VELOBENCH_SOURCE_DIR) + "/../shared/data/" + file; }
inline bool haveShared(const std::string& file) { return std::filesystem::exists(sharedPath(file)); }
// A file of this test process's own folder, removed at exit: two test runs at once (two clones'
// CI on one machine) never write the same file, and nothing is left in /tmp.
inline std::string tempPath(const std::string& name) {
  static const TemporaryFolder folder("velobench-test");
  return folder.file(name);
}

inline void writeBytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}
// The message of the InputError f throws, or "" when it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace velobench::test
