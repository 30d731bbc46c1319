#pragma once
// A measurement that could not be completed although its input and options were good: a process
// of a multi-process run that died or failed, cells of a matrix that failed. The command line
// prints it as one line and exits with status 4 (README, "Exit codes"); what was finished is kept.
#include <stdexcept>

namespace velobench {

class RunFailure : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace velobench
