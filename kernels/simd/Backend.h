#pragma once
// The six x86 backends, their lane counts, the CPU features each needs and the fallback chain
// (paper figure 7):  avx512 -> avx256 -> avx2 -> sse -> scalar,  avx128 -> sse -> scalar.
// The dispatch that picks one lives in Dispatch.cpp, in one place.
#include <optional>
#include <string>
#include <vector>

namespace velobench {

enum class Backend { Scalar, Sse, Avx2, Avx512, Avx256, Avx128 };

inline constexpr Backend kAllBackends[] = {Backend::Scalar, Backend::Sse,    Backend::Avx2,
                                           Backend::Avx512, Backend::Avx256, Backend::Avx128};

const char* backendName(Backend b);
std::optional<Backend> parseBackend(const std::string& name);
int backendLanes(Backend b);
// Compiler flags its translation units were built with (recorded with every result).
const char* backendCompileFlags(Backend b);
bool scalarAutoVectorised();

// Whether this CPU (and OS) runs the backend: cpuid feature bits checked once.
bool cpuSupports(Backend b);
// The next backend to try when b is not supported, or nullopt for scalar.
std::optional<Backend> fallbackOf(Backend b);

struct BackendChoice {
  Backend requested;
  Backend selected;
  bool fellBack() const { return requested != selected; }
  std::string note;  // "avx512 not supported by this CPU: using avx2", empty when none
};

// Follows the fallback chain from `requested` to the first backend the CPU runs.
BackendChoice resolveBackend(Backend requested);
// The best backend of this machine in priority order (avx512, avx256, avx2, avx128, sse,
// scalar), unless the environment variable VELOBENCH_BACKEND names one (then resolved).
BackendChoice defaultBackend();

}  // namespace velobench
