#pragma once
// A private folder under the system's temporary directory ($TMPDIR, else /tmp) for the files a
// command's children write (a matrix's runs, a process group's results, the kernel benchmarks'
// JSON); removed with everything in it when it goes out of scope, exceptions included.
//
// A process killed by SIGKILL (the OOM killer, a batch system's limit) cannot remove its folder,
// so each folder records its owner (the file `owner`: process id and host name), and a new folder
// of the same prefix first removes those of this user whose owner is gone on this host: what
// such a kill left, never a live process's (one of another host sharing the directory, or a
// folder without the record, is left alone).
#include <filesystem>
#include <string>

namespace velobench {

class TemporaryFolder {
public:
  explicit TemporaryFolder(const std::string& prefix);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  std::string file(const std::string& name) const { return (m_path / name).string(); }

  // The folders named prefix-* under `parent` left by processes that are gone (as above); returns
  // how many were removed.
  static int removeAbandoned(const std::filesystem::path& parent, const std::string& prefix);

private:
  std::filesystem::path m_path;
};

}  // namespace velobench
