#include "harness/Statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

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

Distribution describe(std::vector<double> v) {
  Distribution d;
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double q) {
    const double pos = q * double(v.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double f = pos - double(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
  };
  d.min = v.front();
  d.max = v.back();
  d.median = quantile(0.5);
  d.p10 = quantile(0.1);
  d.p90 = quantile(0.9);
  d.mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  if (v.size() > 1 && d.mean != 0) {
    double ss = 0;
    for (double x : v) ss += (x - d.mean) * (x - d.mean);
    d.cv = std::sqrt(ss / double(v.size() - 1)) / d.mean;
  }
  return d;
}

}  // namespace velobench
