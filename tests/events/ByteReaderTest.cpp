// The outputs' check before the work that fills them: a missing or unwritable folder, a folder
// given as a file, and one file named by two options are refused, naming the file; nothing is
// written by the check.
#include "events/ByteReader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "events/Error.h"

using namespace velobench;
namespace fs = std::filesystem;

namespace {
struct ScratchFolder {
  fs::path path = fs::temp_directory_path() / ("velobench-outputs-" + std::to_string(::getpid()));
  ScratchFolder() { fs::create_directories(path); }
  ~ScratchFolder() { fs::remove_all(path); }
};

std::string refusal(const std::vector<PlannedOutput>& outputs) {
  try {
    checkOutputsWritable(outputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(OutputsWritable, WritableFilesPassAndNothingIsWritten) {
  const ScratchFolder dir;
  const std::string a = (dir.path / "a.json").string(), b = (dir.path / "b.json").string();
  EXPECT_EQ(refusal({{"--json", a}, {"--gbench-json", b}, {"--dump-tracks", ""}, {"--x", "-"}, {"--y", "-"}}), "");
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(OutputsWritable, AMissingFolderOrAFolderAsAFileIsRefused) {
  const ScratchFolder dir;
  const std::string missing = (dir.path / "no-such-folder" / "a.json").string();
  const std::string why = refusal({{"--json", missing}});
  EXPECT_NE(why.find(missing), std::string::npos) << why;
  EXPECT_NE(why.find("does not exist"), std::string::npos) << why;
  EXPECT_NE(refusal({{"--json", dir.path.string()}}).find("is a folder"), std::string::npos);
}

TEST(OutputsWritable, OneFileNamedByTwoOptionsIsRefused) {
  const ScratchFolder dir;
  const std::string a = (dir.path / "a.json").string();
  const std::string aAgain = (dir.path / "." / "a.json").string();
  const std::string why = refusal({{"--json", a}, {"--gbench-json", aAgain}});
  EXPECT_NE(why.find("--gbench-json names the file --json writes"), std::string::npos) << why;
  // Through a symbolic link too: the link's target is what would be replaced.
  std::ofstream(a) << "{}";
  fs::create_symlink(a, dir.path / "link.json");
  EXPECT_NE(refusal({{"--json", a}, {"--gbench-json", (dir.path / "link.json").string()}}).find("names the file"), std::string::npos);
}
