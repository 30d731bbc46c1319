#pragma once
// A range check for the options that take a real number. CLI11's Range lets a NaN through
// (every comparison with one is false), and a NaN --min-time ran one pass, a NaN threshold
// flagged nothing: this one takes only a finite number within the bounds.
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace velobench::cli {

inline CLI::Validator finiteRange(double lo, double hi) {
  const std::string bounds = CLI::detail::to_string(lo) + " to " + CLI::detail::to_string(hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value)) return "Value " + text + " is not a number";
        if (!std::isfinite(value) || value < lo || value > hi) return "Value " + text + " not in range " + bounds + " (a finite number)";
        return {};
      },
      "FLOAT in [" + bounds + "]");
}

}  // namespace velobench::cli
