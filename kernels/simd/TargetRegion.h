#pragma once
// The target region of one backend, as Highway's HWY_BEFORE_NAMESPACE: code between
// VELOBENCH_BEGIN_TARGET(name) and VELOBENCH_END_TARGET() is compiled for that backend's
// instruction set (`#pragma GCC target` with the isa and tune of its row in Targets.h), the rest
// of the translation unit for the baseline. No translation unit is built with -m flags, so a
// standard-library function instantiated from a header outside every region (std::vector,
// std::sort) is baseline code in every object file, and whichever copy the linker keeps is safe
// for every backend: an AVX-512 copy can never be taken for the SSE path. Headers are therefore
// included before a region opens; only what is written inside one takes its target.
#include "kernels/simd/Targets.h"

#define VELOBENCH_DO_PRAGMA(x) _Pragma(#x)
#if defined(__clang__)
// Clang (the fuzz build) has no `#pragma GCC target`; like Highway it gives every function of
// the region the target attribute. Its target attribute takes no vector-width preference, which
// only steers auto-vectorisation: the backends' own vectors are written out.
#define VELOBENCH_TARGET_PRAGMA_(Id, name, lanes, next, isa, tune, what) \
  VELOBENCH_DO_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define VELOBENCH_BEGIN_TARGET(name) VELOBENCH_APPLY(VELOBENCH_TARGET_PRAGMA_, VELOBENCH_CAT(VELOBENCH_BACKEND_, name))
#define VELOBENCH_END_TARGET() _Pragma("clang attribute pop")
#else
#define VELOBENCH_TARGET_PRAGMA_(Id, name, lanes, next, isa, tune, what) VELOBENCH_DO_PRAGMA(GCC target(isa, tune))
#define VELOBENCH_BEGIN_TARGET(name) \
  _Pragma("GCC push_options") VELOBENCH_APPLY(VELOBENCH_TARGET_PRAGMA_, VELOBENCH_CAT(VELOBENCH_BACKEND_, name))
#define VELOBENCH_END_TARGET() _Pragma("GCC pop_options")
#endif
