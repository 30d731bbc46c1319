#include "harness/Checksum.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "events/Error.h"

namespace velobench {

namespace {
struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void add(const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  }
};

void addFile(Fnv1a& f, const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throwInputError(p.string(), "cannot be read");
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    f.add(buf.data(), static_cast<std::size_t>(in.gcount()));
  }
}
}  // namespace

std::string checksumPath(const std::string& path) {
  namespace fs = std::filesystem;
  Fnv1a f;
  if (fs::is_directory(path)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(path))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& p : files) {
      const std::string rel = fs::relative(p, path).string();
      f.add(rel.data(), rel.size());
      addFile(f, p);
    }
  } else {
    addFile(f, path);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

}  // namespace velobench
