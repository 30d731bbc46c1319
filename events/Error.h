#pragma once
// Errors raised for bad input. Every message names the file and what is wrong, so the
// command line can print it as one line and exit with status 2.
#include <cstdio>
#include <stdexcept>
#include <string>

namespace velobench {

class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void throwInputError(const std::string& file, const std::string& what) {
  throw InputError(file + ": " + what);
}

// What a reader found worth saying about input it accepted (one line on stderr; nothing if empty).
inline void printInputNote(const std::string& note) {
  if (!note.empty()) std::fprintf(stderr, "velobench: note: %s\n", note.c_str());
}

}  // namespace velobench
