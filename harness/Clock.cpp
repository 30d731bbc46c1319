#include "harness/Clock.h"

#include <chrono>
#include <x86intrin.h>

namespace velobench {

double tscHz() {
  static const double hz = [] {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    const auto c0 = __rdtsc();
    while (clock::now() - t0 < std::chrono::milliseconds(20)) {
    }
    const auto c1 = __rdtsc();
    const auto t1 = clock::now();
    return double(c1 - c0) / std::chrono::duration<double>(t1 - t0).count();
  }();
  return hz;
}

}  // namespace velobench
