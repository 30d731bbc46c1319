#include "reco/Gec.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace velobench {

std::string GecConfig::describe() const {
  switch (mode) {
    case Mode::Fraction: return "drop the " + std::to_string(fraction * 100.0).substr(0, 4) + "% of events with the most super pixels";
    case Mode::MaxSps: return "drop events with more than " + std::to_string(maxSps) + " super pixels";
    case Mode::Off: return "off";
  }
  return "";
}

GecConfig parseGec(const std::string& value) {
  GecConfig c;
  if (value == "off") {
    c.mode = GecConfig::Mode::Off;
    return c;
  }
  std::size_t pos = 0;
  double f = -1;
  try {
    f = std::stod(value, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != value.size() || !(f >= 0.0 && f < 1.0)) throw std::invalid_argument("--gec takes 'off' or a fraction in [0, 1), not '" + value + "'");
  c.fraction = f;
  return c;
}

GecResult applyGec(const std::vector<std::uint64_t>& sps, const GecConfig& config) {
  GecResult r;
  const std::size_t n = sps.size();
  std::vector<char> keep(n, 1);
  if (config.mode == GecConfig::Mode::Fraction && n) {
    // The floor(fraction * n) largest events go; ties broken by input order, so the count is exact.
    const auto drop = static_cast<std::size_t>(std::floor(config.fraction * double(n) + 1e-9));
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return sps[a] > sps[b]; });
    for (std::size_t k = 0; k < drop; ++k) keep[order[k]] = 0;
  } else if (config.mode == GecConfig::Mode::MaxSps) {
    for (std::size_t i = 0; i < n; ++i) keep[i] = sps[i] <= config.maxSps;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) {
      r.kept.push_back(i);
      r.threshold = std::max(r.threshold, sps[i]);
    } else {
      ++r.dropped;
    }
  }
  return r;
}

}  // namespace velobench
