#include "harness/ProcessGroup.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "events/Error.h"
#include "harness/RunFailure.h"
#include "harness/TemporaryFolder.h"
#include "harness/RunContext.h"

namespace velobench {

void ProcessSync::arriveAndWait() const {
  const char ready = 'r';
  if (::write(readyFd, &ready, 1) != 1) throw std::runtime_error("process barrier: the parent is gone");
  char go;
  while (::read(goFd, &go, 1) > 0) {
  }  // EOF: the parent closed the pipe for everybody at once
}

ProcessSync parseProcessSync(const std::string& fds) {
  ProcessSync s;
  if (std::sscanf(fds.c_str(), "%d,%d", &s.readyFd, &s.goFd) != 2) throwInputError("--process-sync", "expects READY_FD,GO_FD");
  return s;
}

std::vector<nlohmann::json> runProcessGroup(int processes, const std::vector<std::string>& baseArgs) {
  namespace fs = std::filesystem;
  const TemporaryFolder folder("velobench-processes");
  const fs::path& dir = folder.path();
  int go[2];
  if (pipe(go) != 0) throw std::runtime_error("pipe failed");
  const std::string exe = selfExecutable();
  std::vector<pid_t> pids;
  std::vector<int> readyFds;
  for (int k = 0; k < processes; ++k) {
    int ready[2];
    if (pipe(ready) != 0) throw std::runtime_error("pipe failed");
    std::vector<std::string> args = baseArgs;
    args.insert(args.begin(), exe);
    args.insert(args.end(), {"--process-index", std::to_string(k), "--process-sync", std::to_string(ready[1]) + "," + std::to_string(go[0]),
                             "--process-result", (dir / ("process-" + std::to_string(k) + ".json")).string()});
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      ::close(go[1]);
      ::close(ready[0]);
      for (int fd : readyFds) ::close(fd);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      std::fprintf(stderr, "velobench: cannot run %s: %s\n", exe.c_str(), std::strerror(errno));
      _exit(127);
    }
    ::close(ready[1]);
    pids.push_back(pid);
    readyFds.push_back(ready[0]);
  }
  ::close(go[0]);
  // The barrier: every child warm (one byte each), or one gone (EOF) which fails the group.
  std::string failure;
  for (int k = 0; k < processes && failure.empty(); ++k) {
    char c;
    if (::read(readyFds[static_cast<std::size_t>(k)], &c, 1) != 1)
      failure = "process " + std::to_string(k) + " of " + std::to_string(processes) + " ended before it was ready";
  }
  ::close(go[1]);  // releases them all
  for (int fd : readyFds) ::close(fd);
  std::vector<nlohmann::json> results;
  for (int k = 0; k < processes; ++k) {
    int status = 0;
    waitpid(pids[static_cast<std::size_t>(k)], &status, 0);
    const std::string which = "process " + std::to_string(k) + " of " + std::to_string(processes);
    if (failure.empty() && WIFSIGNALED(status))
      failure = which + " was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    else if (failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      failure = which + " exited with status " + std::to_string(WEXITSTATUS(status)) + " (its own message is above)";
    if (failure.empty()) {
      std::ifstream in(dir / ("process-" + std::to_string(k) + ".json"));
      std::stringstream text;
      text << in.rdbuf();
      results.push_back(nlohmann::json::parse(text.str(), nullptr, false));
      if (results.back().is_discarded()) failure = which + " wrote no result";
    }
  }
  if (!failure.empty()) throw RunFailure("run failed: " + failure + "; the other processes' results are discarded");
  return results;
}

CombinedRate combineOverCommonWindow(const std::vector<std::vector<std::uint64_t>>& doneTicks, double ticksPerSecond) {
  CombinedRate r;
  std::uint64_t from = 0, to = ~std::uint64_t(0);
  for (const auto& d : doneTicks) {
    if (d.size() < 2) return r;
    from = std::max(from, d[d.size() / 10]);
    to = std::min(to, d[d.size() - d.size() / 10 - 1]);
  }
  if (to <= from) return r;
  for (const auto& d : doneTicks)
    r.events += static_cast<std::uint64_t>(std::upper_bound(d.begin(), d.end(), to) - std::upper_bound(d.begin(), d.end(), from));
  r.seconds = double(to - from) / ticksPerSecond;
  r.eventsPerSecond = double(r.events) / r.seconds;
  return r;
}

}  // namespace velobench
