#pragma once
// The statistics of the harness.
//
// The throughput statistic of the paper (section 3.1): events per second over the middle 80% of
// the events processed, from each event's completion time, so that the start (threads ramping
// up) and the end (threads running out of work) do not count. Repetitions are summarised by
// median, min, max and the coefficient of variation (standard deviation over mean).
#include <cstdint>
#include <vector>

namespace velobench {

struct MiddleRate {
  double eventsPerSecond = 0;
  std::size_t events = 0;  // in the middle window
  double seconds = 0;      // its length
};

// `doneTicks`: each event's completion time stamp (any order; sorted here), `ticksPerSecond` the
// clock's rate. The window runs from the completion of the event at 10% to the one at 90%.
MiddleRate middle80Rate(std::vector<std::uint64_t> doneTicks, double ticksPerSecond);

struct Distribution {
  std::size_t count = 0;
  double median = 0, min = 0, max = 0, mean = 0, p10 = 0, p90 = 0;
  double cv = 0;  // standard deviation / mean (sample standard deviation; 0 for one value)
};
Distribution describe(std::vector<double> values);

}  // namespace velobench
