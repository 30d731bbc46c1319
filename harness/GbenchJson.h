#pragma once
// A results file in Google Benchmark's JSON format, so that Google Benchmark's
// tools/compare.py compares two runs: `context`, and in `benchmarks` one entry per repetition
// of every cell, named after the cell (real_time and cpu_time per event in ns, iterations =
// events, items_per_second = events/s), followed by the cell's aggregates as Google Benchmark
// names them (_mean, _median, _stddev, _cv). Kernel benchmarks already in Google Benchmark's
// form (a "kernels" section) are appended as they are.
#include <nlohmann/json.hpp>

namespace velobench {

nlohmann::json gbenchJson(const nlohmann::json& results);

}  // namespace velobench
