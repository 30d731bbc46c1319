// Selects the backend that the -inl.h sources included after it are compiled for, as Highway's
// foreach_target.h: a translation unit defines VELOBENCH_TARGET to a backend name of
// simd/Targets.h and includes this once (the generated kernels/backends/*.cpp and
// reco/backends/*.cpp do). Each -inl.h then opens that backend's target region and namespace,
// velobench::backend_<name>, with `s` naming its SIMD wrapper. No include guard on purpose:
// selecting another backend in the same translation unit flips VELOBENCH_TARGET_TOGGLE, which
// re-arms the per-target guard of every -inl.h.
#ifndef VELOBENCH_TARGET
#error "define VELOBENCH_TARGET to a backend name of kernels/simd/Targets.h before including ForTarget.h"
#endif

#include "kernels/simd/TargetRegion.h"

#undef VELOBENCH_TARGET_NS
#define VELOBENCH_TARGET_NS VELOBENCH_CAT(backend_, VELOBENCH_TARGET)

#ifdef VELOBENCH_TARGET_TOGGLE
#undef VELOBENCH_TARGET_TOGGLE
#else
#define VELOBENCH_TARGET_TOGGLE
#endif
