#pragma once
// The backends as values (their table is simd/Targets.h) and the choice of one at run time
// (simd/Dispatch.cpp, the one place that looks at the CPU).
#include <optional>
#include <string>

#include "kernels/simd/Targets.h"

namespace velobench {

#define VELOBENCH_ENUM_(Id, name, lanes, next, isa, tune, what) Id,
enum class Backend { VELOBENCH_BACKENDS(VELOBENCH_ENUM_) };
#undef VELOBENCH_ENUM_

#define VELOBENCH_ENUM_(Id, name, lanes, next, isa, tune, what) Backend::Id,
inline constexpr Backend kAllBackends[] = {VELOBENCH_BACKENDS(VELOBENCH_ENUM_)};
#undef VELOBENCH_ENUM_

// A backend's row of simd/Targets.h.
struct BackendInfo {
  Backend backend;
  const char* name;
  int lanes;
  std::optional<Backend> next;  // fallback
  const char* isa;              // GCC target features = CPU features needed
  const char* tune;
  const char* what;
};
const BackendInfo& backendInfo(Backend b);
inline const char* backendName(Backend b) { return backendInfo(b).name; }
std::optional<Backend> parseBackend(const std::string& name);
std::string backendNameList();  // "scalar, sse, avx2, avx512, avx256, avx128"

// How its translation units were compiled: the target options and, for scalar, the
// auto-vectorisation flags (recorded with every result).
std::string backendCompileFlags(Backend b);
bool scalarAutoVectorised();

// Whether this CPU (and OS) has every feature of the backend's isa; cpuid is read once.
bool cpuSupports(Backend b);
// The features of the backend's isa this CPU lacks, comma-separated ("" when it runs).
std::string missingCpuFeatures(Backend b);

struct BackendChoice {
  Backend requested;
  Backend selected;
  bool fellBack() const { return requested != selected; }
  std::string note;  // "avx512 not supported by this CPU: using avx2", empty when none
};

// Follows the fallback chain from `requested` to the first backend the CPU runs.
BackendChoice resolveBackend(Backend requested);
// The choice for an override value (VELOBENCH_BACKEND): null or empty gives the best backend of
// this machine in priority order; a backend name is resolved; anything else is an InputError
// naming the valid values.
BackendChoice chooseBackend(const char* overrideValue);
// chooseBackend(getenv("VELOBENCH_BACKEND")), made once on first use.
const BackendChoice& defaultBackend();

}  // namespace velobench
