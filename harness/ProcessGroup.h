#pragma once
// Several processes measured as one: P copies of this binary (fork/exec), one per process of a
// placement, each loading and warming up on its own, then started together after a barrier
// (each child reports ready on its own pipe; the parent closes one shared pipe to release them
// all at once). The parent then sums their events over the window common to all of them.
//
// Child side: `velobench run ... --process-index K --process-sync READY_FD,GO_FD
// --process-result FILE` (options the parent adds; not for people).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace velobench {

struct ProcessSync {
  int readyFd = -1, goFd = -1;
  bool active() const { return readyFd >= 0; }
  void arriveAndWait() const;  // tells the parent it is warm, blocks until released
};
ProcessSync parseProcessSync(const std::string& fds);  // "R,G"

// Runs `argvForChild(k)` for k in [0, processes) and returns each child's result file as
// JSON. Throws std::runtime_error naming a child that failed (its stderr is the parent's).
std::vector<nlohmann::json> runProcessGroup(int processes, const std::vector<std::string>& baseArgs);

struct CombinedRate {
  double eventsPerSecond = 0;
  std::uint64_t events = 0;
  double seconds = 0;
};
// Each process's sorted completion stamps; the window runs from the latest of their 10% points
// to the earliest of their 90% points, and the events of every process completed in it count.
CombinedRate combineOverCommonWindow(const std::vector<std::vector<std::uint64_t>>& doneTicks, double ticksPerSecond);

}  // namespace velobench
