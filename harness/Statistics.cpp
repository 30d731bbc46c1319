#include "harness/Statistics.h"

#include <algorithm>

namespace velobench {

MiddleRate middle80Rate(std::vector<std::uint64_t> doneTicks, double ticksPerSecond) {
  MiddleRate r;
  const std::size_t total = doneTicks.size();
  if (total < 2) return r;
  std::sort(doneTicks.begin(), doneTicks.end());
  const std::size_t lo = total / 10, hi = total - total / 10 - 1;
  r.events = hi - lo;
  r.seconds = double(doneTicks[hi] - doneTicks[lo]) / ticksPerSecond;
  r.eventsPerSecond = r.seconds > 0 ? double(r.events) / r.seconds : 0.0;
  return r;
}

}  // namespace velobench
