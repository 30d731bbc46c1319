#include "events/TimeResolution.h"

#include <cmath>
#include <numbers>

namespace velobench {

namespace {

// splitmix64's finaliser: a bijection of 64 bits with full avalanche, so consecutive keys give
// independent-looking words (Steele, Lea and Flood 2014).
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// (0, 1]: never 0, so the logarithm below is finite.
double unitInterval(std::uint64_t word) { return (static_cast<double>(word >> 11) + 1.0) * 0x1.0p-53; }

}  // namespace

double timeErrorOf(std::uint64_t seed, std::uint64_t eventNumber, std::uint64_t index) {
  const std::uint64_t key = mix64(mix64(seed ^ 0x9e3779b97f4a7c15ull) ^ eventNumber) ^ (index * 0x9e3779b97f4a7c15ull);
  const double u1 = unitInterval(mix64(key)), u2 = unitInterval(mix64(key + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);  // Box-Muller
}

void smearSuperPixelTimes(Event& event, const TimeResolution& resolution) {
  if (!resolution.on()) return;
  auto& times = event.banks.spTime;
  for (std::size_t i = 0; i < times.size(); ++i)
    if (std::isfinite(times[i])) times[i] += static_cast<float>(resolution.sigma * timeErrorOf(resolution.seed, event.number, i));
}

void smearSuperPixelTimes(std::vector<Event>& events, const TimeResolution& resolution) {
  for (auto& ev : events) smearSuperPixelTimes(ev, resolution);
}

}  // namespace velobench
