// Runtime backend selection: cpuid feature checks, fallback chain, environment override.
#include <cstdlib>

#include "kernels/simd/Backend.h"
#include "kernels/simd/BackendFlags.h"

namespace velobench {

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Scalar: return "scalar";
    case Backend::Sse: return "sse";
    case Backend::Avx2: return "avx2";
    case Backend::Avx512: return "avx512";
    case Backend::Avx256: return "avx256";
    case Backend::Avx128: return "avx128";
  }
  return "?";
}

std::optional<Backend> parseBackend(const std::string& name) {
  for (Backend b : kAllBackends)
    if (name == backendName(b)) return b;
  return std::nullopt;
}

int backendLanes(Backend b) {
  switch (b) {
    case Backend::Scalar: return 1;
    case Backend::Sse: return 4;
    case Backend::Avx2: return 8;
    case Backend::Avx512: return 16;
    case Backend::Avx256: return 8;
    case Backend::Avx128: return 4;
  }
  return 1;
}

const char* backendCompileFlags(Backend b) {
  switch (b) {
    case Backend::Scalar: return VELOBENCH_FLAGS_SCALAR;
    case Backend::Sse: return VELOBENCH_FLAGS_SSE;
    case Backend::Avx2: return VELOBENCH_FLAGS_AVX2;
    case Backend::Avx512: return VELOBENCH_FLAGS_AVX512;
    case Backend::Avx256: return VELOBENCH_FLAGS_AVX256;
    case Backend::Avx128: return VELOBENCH_FLAGS_AVX128;
  }
  return "";
}

bool scalarAutoVectorised() { return VELOBENCH_SCALAR_AUTOVEC_ON != 0; }

bool cpuSupports(Backend b) {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  switch (b) {
    case Backend::Scalar: return true;
    case Backend::Sse: return __builtin_cpu_supports("sse4.2");
    case Backend::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Backend::Avx512:
    case Backend::Avx256:
    case Backend::Avx128: return avx512 && __builtin_cpu_supports("fma");
  }
  return false;
}

std::optional<Backend> fallbackOf(Backend b) {
  switch (b) {
    case Backend::Avx512: return Backend::Avx256;
    case Backend::Avx256: return Backend::Avx2;
    case Backend::Avx2: return Backend::Sse;
    case Backend::Avx128: return Backend::Sse;
    case Backend::Sse: return Backend::Scalar;
    case Backend::Scalar: return std::nullopt;
  }
  return std::nullopt;
}

BackendChoice resolveBackend(Backend requested) {
  BackendChoice c{requested, requested, {}};
  while (!cpuSupports(c.selected)) {
    const auto next = fallbackOf(c.selected);
    if (!next) break;
    c.selected = *next;
  }
  if (c.fellBack())
    c.note = std::string(backendName(requested)) + " not supported by this CPU: using " + backendName(c.selected);
  return c;
}

BackendChoice defaultBackend() {
  if (const char* env = std::getenv("VELOBENCH_BACKEND")) {
    if (auto b = parseBackend(env)) {
      auto c = resolveBackend(*b);
      c.note = "VELOBENCH_BACKEND=" + std::string(env) + (c.note.empty() ? "" : "; " + c.note);
      return c;
    }
  }
  for (Backend b : {Backend::Avx512, Backend::Avx256, Backend::Avx2, Backend::Avx128, Backend::Sse, Backend::Scalar})
    if (cpuSupports(b)) return {b, b, {}};
  return {Backend::Scalar, Backend::Scalar, {}};
}

}  // namespace velobench
