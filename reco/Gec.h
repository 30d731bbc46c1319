#pragma once
// Global event cut (paper section 3.1): events with the most super pixels are dropped, by
// default the 7% largest of the input; or those above an absolute SP count; or none.
#include <cstdint>
#include <string>
#include <vector>

namespace velobench {

struct GecConfig {
  enum class Mode { Fraction, MaxSps, Off };
  Mode mode = Mode::Fraction;
  double fraction = 0.07;
  std::uint64_t maxSps = 0;
  std::string describe() const;
};

// Parses "--gec" values: "off" or a fraction in [0, 1).
GecConfig parseGec(const std::string& value);

struct GecResult {
  std::vector<std::size_t> kept;  // indices of the events that pass, in input order
  std::uint64_t threshold = 0;    // largest SP count kept
  std::size_t dropped = 0;
};

GecResult applyGec(const std::vector<std::uint64_t>& spCounts, const GecConfig& config);

}  // namespace velobench
