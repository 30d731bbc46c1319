#pragma once
// Running another program (velobench itself, velobench-kernels) as a child whose stdout and
// stderr go to a log file, and reading back the log's last line for a one-line error.
#include <csignal>
#include <string>
#include <vector>

namespace velobench::cli {

// Runs args[0] with args; returns its wait status. With `interrupted`, a signal that sets it
// while the child runs stops the child (SIGTERM) and the call returns -1.
int runChild(const std::vector<std::string>& args, const std::string& log, const volatile std::sig_atomic_t* interrupted = nullptr);
std::string lastLine(const std::string& path);  // "" when there is none

}  // namespace velobench::cli
