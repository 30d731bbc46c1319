#include "harness/TemporaryFolder.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "events/Error.h"

namespace velobench {

namespace {
constexpr const char* kOwnerFile = "owner";

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

// Whether the folder's recorded owner is a process of this host that no longer exists.
bool ownerIsGone(const std::filesystem::path& folder) {
  std::ifstream in(folder / kOwnerFile);
  long pid = 0;
  std::string host;
  if (!(in >> pid >> host) || pid <= 0 || host != hostName()) return false;
  return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}
}  // namespace

int TemporaryFolder::removeAbandoned(const std::filesystem::path& parent, const std::string& prefix) {
  int removed = 0;
  std::error_code ec;
  const std::string start = prefix + "-";
  for (std::filesystem::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    struct stat st {};
    if (name.rfind(start, 0) != 0 || lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != geteuid()) continue;
    if (!ownerIsGone(it->path())) continue;
    std::error_code removeError;
    if (std::filesystem::remove_all(it->path(), removeError) > 0 && !removeError) ++removed;
  }
  return removed;
}

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  // $TMPDIR naming no folder is the user's setting, not a fault of ours: said as bad input.
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::temp_directory_path(ec);
  if (ec) {
    const char* tmpdir = std::getenv("TMPDIR");
    throwInputError(std::string("$TMPDIR ") + (tmpdir ? tmpdir : ""), "not a folder to write temporary files in (" + ec.message() + ")");
  }
  removeAbandoned(parent, prefix);
  std::string pattern = (parent / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throwInputError(pattern, std::string("cannot create this temporary folder (") + std::strerror(errno) + ")");
  m_path = pattern;
  std::ofstream(m_path / kOwnerFile) << getpid() << ' ' << hostName() << '\n';
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  std::filesystem::remove_all(m_path, ec);
}

}  // namespace velobench
