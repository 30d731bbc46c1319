#pragma once
// What every fuzz target shares: the bundled data folder, the one exception a target may
// throw (InputError: a refusal with a message, which is the product working), and a file on
// tmpfs for the readers that take a path.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace velobench::fuzz {

inline std::string dataPath(const char* file) { return std::string(VELOBENCH_DATA_DIR) + "/" + file; }

// A per-process scratch file (libFuzzer's -jobs run several processes), rewritten per input.
inline std::string writeScratchFile(const char* suffix, const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const char* shm = "/dev/shm";
    return std::string(access(shm, W_OK) == 0 ? shm : "/tmp");
  }();
  const std::string path = dir + "/velobench-fuzz-" + std::to_string(getpid()) + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

}  // namespace velobench::fuzz
