// Runtime backend selection, all of it: the CPU's features (cpuid through GCC's builtins, read
// once), the fallback chain and the VELOBENCH_BACKEND override. The backends' rows are in
// simd/Targets.h.
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "events/Error.h"
#include "kernels/simd/Backend.h"
#include "kernels/simd/BackendFlags.h"

namespace velobench {

namespace {

// The `next` column names an enum constant, or None.
namespace fallback {
using enum Backend;
constexpr std::optional<Backend> None = std::nullopt;
}  // namespace fallback
#define VELOBENCH_INFO_(Id, name, lanes, next, isa, tune, what) \
  BackendInfo{Backend::Id, #name, lanes, fallback::next, isa, tune, what},
const BackendInfo kInfo[] = {VELOBENCH_BACKENDS(VELOBENCH_INFO_)};
#undef VELOBENCH_INFO_

// Every feature a row of Targets.h may name, with its check (the builtin needs a literal).
#define VELOBENCH_FEATURES(X) \
  X("sse2") X("sse4.2") X("popcnt") X("avx2") X("fma") X("bmi") X("bmi2") X("avx512f") X("avx512vl") X("avx512bw") X("avx512dq")

struct CpuFeatures {
  std::vector<std::pair<std::string, bool>> known;
  CpuFeatures() {
    __builtin_cpu_init();
#define VELOBENCH_CHECK_(f) known.emplace_back(f, __builtin_cpu_supports(f) != 0);
    VELOBENCH_FEATURES(VELOBENCH_CHECK_)
#undef VELOBENCH_CHECK_
  }
  bool has(const std::string& feature) const {
    for (const auto& [name, present] : known)
      if (name == feature) return present;
    throw std::logic_error("simd/Targets.h names the CPU feature '" + feature + "' that Dispatch.cpp cannot check");
  }
};

const CpuFeatures& cpuFeatures() {
  static const CpuFeatures features;
  return features;
}

}  // namespace

const BackendInfo& backendInfo(Backend b) { return kInfo[static_cast<int>(b)]; }

std::optional<Backend> parseBackend(const std::string& name) {
  for (const auto& info : kInfo)
    if (name == info.name) return info.backend;
  return std::nullopt;
}

std::string backendNameList() {
  std::string out;
  for (const auto& info : kInfo) out += (out.empty() ? "" : ", ") + std::string(info.name);
  return out;
}

std::string backendCompileFlags(Backend b) {
  const auto& info = backendInfo(b);
  std::string flags = std::string("target(") + info.isa + "," + info.tune + ")";
  if (b == Backend::Scalar && *VELOBENCH_FLAGS_SCALAR) flags += std::string(" ") + VELOBENCH_FLAGS_SCALAR;
  return flags;
}

bool scalarAutoVectorised() { return VELOBENCH_SCALAR_AUTOVEC_ON != 0; }

std::string missingCpuFeatures(Backend b) {
  std::stringstream isa(backendInfo(b).isa);
  std::string feature, missing;
  while (std::getline(isa, feature, ','))
    if (!cpuFeatures().has(feature)) missing += (missing.empty() ? "" : ",") + feature;
  return missing;
}

bool cpuSupports(Backend b) { return missingCpuFeatures(b).empty(); }

BackendChoice resolveBackend(Backend requested) {
  BackendChoice c{requested, requested, {}};
  while (!cpuSupports(c.selected)) c.selected = *backendInfo(c.selected).next;  // scalar always runs
  if (c.fellBack())
    c.note = std::string(backendName(requested)) + " not supported by this CPU: using " + backendName(c.selected);
  return c;
}

BackendChoice chooseBackend(const char* overrideValue) {
  if (overrideValue && *overrideValue) {
    const auto b = parseBackend(overrideValue);
    if (!b)
      throw InputError(std::string("VELOBENCH_BACKEND=") + overrideValue + ": not a backend (valid: " + backendNameList() + ")");
    auto c = resolveBackend(*b);
    c.note = "VELOBENCH_BACKEND=" + std::string(overrideValue) + (c.note.empty() ? "" : "; " + c.note);
    return c;
  }
  using enum Backend;
  for (Backend b : {VELOBENCH_BACKEND_PRIORITY})
    if (cpuSupports(b)) return {b, b, {}};
  return {Backend::Scalar, Backend::Scalar, {}};
}

const BackendChoice& defaultBackend() {
  static const BackendChoice choice = chooseBackend(std::getenv("VELOBENCH_BACKEND"));
  return choice;
}

}  // namespace velobench
