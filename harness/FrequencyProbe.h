#pragma once
// The effective core clock, measured: a chain of dependent 1-cycle scalar adds timed against the
// TSC gives cycles per second whatever the CPU reports. The vector classes run the same chain
// with independent vector work of their width interleaved ("light": integer adds, "heavy": FMAs,
// what sets the frequency licence on Intel parts), so the clock is read while that unit is busy.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace velobench {

enum class FrequencyClass { Scalar, Light128, Heavy128, Light256, Heavy256, Light512, Heavy512 };
inline constexpr FrequencyClass kAllFrequencyClasses[] = {FrequencyClass::Scalar,   FrequencyClass::Light128, FrequencyClass::Heavy128,
                                                          FrequencyClass::Light256, FrequencyClass::Heavy256, FrequencyClass::Light512,
                                                          FrequencyClass::Heavy512};

const char* frequencyClassName(FrequencyClass c);  // "scalar", "128-light", "128-heavy", ...
bool cpuRunsClass(FrequencyClass c);
// Of the classes this CPU runs, those a backend of `lanes` 32-bit lanes uses (scalar for 1).
std::vector<FrequencyClass> classesOfWidth(int bits);

// Measures the calling thread's core clock in Hz for a class, over about `seconds`.
double measureFrequency(FrequencyClass c, double seconds = 0.005);

// The classes (default: every class this CPU runs) on each of `cpus` in turn, a thread bound to
// each (an empty list measures on an unbound thread). JSON: {"cpus": [...], "method",
// "ghz": {class: {cpu: GHz}}, "median_ghz": {class: GHz}}.
nlohmann::json probeFrequencies(const std::vector<int>& cpus, double seconds = 0.005, std::vector<FrequencyClass> classes = {});

}  // namespace velobench
