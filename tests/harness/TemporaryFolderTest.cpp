#include "harness/TemporaryFolder.h"

#include <gtest/gtest.h>

#include "events/Error.h"

#include <cstdlib>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

using namespace velobench;
namespace fs = std::filesystem;

namespace {
std::string thisHost() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// A process id that was just in use and is now gone: a child that exits at once, reaped.
pid_t pidOfAFinishedChild() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return pid;
}

// $TMPDIR set for one scope, restored (or unset again) at its end.
class ScopedTmpdir {
public:
  explicit ScopedTmpdir(const fs::path& dir) : m_had(std::getenv("TMPDIR") != nullptr), m_saved(m_had ? std::getenv("TMPDIR") : "") {
    setenv("TMPDIR", dir.c_str(), 1);
  }
  ~ScopedTmpdir() {
    if (m_had) setenv("TMPDIR", m_saved.c_str(), 1);
    else unsetenv("TMPDIR");
  }

private:
  bool m_had;
  std::string m_saved;
};

fs::path folderWithOwner(const fs::path& parent, const std::string& name, const std::string& owner) {
  const fs::path p = parent / name;
  fs::create_directories(p);
  std::ofstream(p / "cell.json") << "{}";
  if (!owner.empty()) std::ofstream(p / "owner") << owner << '\n';
  return p;
}
}  // namespace

TEST(TemporaryFolder, RemovedWithItsFilesAtTheEndOfItsScope) {
  fs::path kept;
  {
    const TemporaryFolder folder("velobench-test");
    kept = folder.path();
    std::ofstream(folder.file("a.json")) << "{}";
    EXPECT_TRUE(fs::is_directory(kept));
    std::ifstream owner(kept / "owner");
    long pid = 0;
    std::string host;
    ASSERT_TRUE(owner >> pid >> host);
    EXPECT_EQ(pid, getpid());
    EXPECT_EQ(host, thisHost());
  }
  EXPECT_FALSE(fs::exists(kept));
}

TEST(TemporaryFolder, ANewOneRemovesOnlyWhatProcessesThatAreGoneLeft) {
  const fs::path parent = fs::temp_directory_path() / ("velobench-folder-test-" + std::to_string(getpid()));
  fs::remove_all(parent);
  fs::create_directories(parent);
  const std::string gone = std::to_string(pidOfAFinishedChild()) + " " + thisHost();
  const fs::path abandoned = folderWithOwner(parent, "velobench-matrix-AAAAAA", gone);
  const fs::path live = folderWithOwner(parent, "velobench-matrix-BBBBBB", std::to_string(getpid()) + " " + thisHost());
  const fs::path otherHost = folderWithOwner(parent, "velobench-matrix-CCCCCC", std::to_string(pidOfAFinishedChild()) + " not-" + thisHost());
  const fs::path noRecord = folderWithOwner(parent, "velobench-matrix-DDDDDD", "");
  const fs::path otherPrefix = folderWithOwner(parent, "velobench-kernels-EEEEEE", gone);
  const fs::path garbled = folderWithOwner(parent, "velobench-matrix-FFFFFF", "twelve");

  EXPECT_EQ(TemporaryFolder::removeAbandoned(parent, "velobench-matrix"), 1);
  EXPECT_FALSE(fs::exists(abandoned));
  for (const auto& p : {live, otherHost, noRecord, otherPrefix, garbled}) EXPECT_TRUE(fs::exists(p / "cell.json")) << p;

  // And through the constructor, under $TMPDIR: the other prefix's abandoned folder goes too.
  {
    const ScopedTmpdir tmpdir(parent);
    const TemporaryFolder folder("velobench-kernels");
    EXPECT_FALSE(fs::exists(otherPrefix));
    EXPECT_EQ(folder.path().parent_path(), parent);
  }
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(parent);
}

TEST(TemporaryFolder, ATmpdirThatIsNoFolderIsTheUsersInputError) {
  const fs::path missing = fs::temp_directory_path() / ("velobench-no-such-folder-" + std::to_string(getpid()));
  std::string message;
  try {
    const ScopedTmpdir tmpdir(missing);
    const TemporaryFolder folder("velobench-test");
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("$TMPDIR " + missing.string() + ": not a folder"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(missing));
}
