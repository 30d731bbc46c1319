#pragma once
// The six SIMD backends, described once. Everything else derives from this table: the Backend
// enum and its descriptions (simd/Backend.h), the CPU check and the fallback chain
// (simd/Dispatch.cpp), the target region every per-backend translation unit is compiled in
// (simd/TargetRegion.h), and the generated translation units (kernels/CMakeLists.txt and
// reco/CMakeLists.txt read the names from VELOBENCH_BACKEND_NAMES below).
//
// One row per backend, (Id, name, lanes, next, isa, tune, what):
//   Id     the Backend enum constant           name   on the command line and in results
//   lanes  32-bit lanes per vector             next   the backend to fall back to (None: last)
//   isa    GCC target features, which are also the CPU features the backend needs (cpuid)
//   tune   further GCC target options: the vector width preference, not a CPU feature
//   what   one line for people
//
// Fallback chains (paper figure 7): avx512 -> avx256 -> avx2 -> sse -> scalar; avx128 -> sse.
// avx256 and avx128 are not AVX2 and SSE: they are AVX-512VL encodings at 256 and 128 bits with
// mask registers (masked loads and stores, compress), so they need an AVX-512 CPU; the paper
// measures them to separate the effect of the register width from that of the instruction set.
// Scalar's isa is the x86-64 baseline (every x86-64 CPU has SSE2).
#define VELOBENCH_ISA_AVX512 "avx512f,avx512vl,avx512bw,avx512dq,fma,bmi,bmi2,popcnt"

#define VELOBENCH_BACKEND_scalar                                                                 \
  (Scalar, scalar, 1, None, "sse2", "prefer-vector-width=none",                                  \
   "one lane, plain C++ (built without auto-vectorisation unless VELOBENCH_SCALAR_AUTOVEC=ON)")
#define VELOBENCH_BACKEND_sse                                                                    \
  (Sse, sse, 4, Scalar, "sse4.2,popcnt", "prefer-vector-width=128",                              \
   "SSE4.2: 4 lanes, vector masks, compress by a 16-entry shuffle table, no FMA (mul + add)")
#define VELOBENCH_BACKEND_avx2                                                                   \
  (Avx2, avx2, 8, Sse, "avx2,fma,bmi,bmi2,popcnt", "prefer-vector-width=256",                    \
   "AVX2 + FMA: 8 lanes, vector masks, compress by a 256-entry permutation table")
#define VELOBENCH_BACKEND_avx512                                                                 \
  (Avx512, avx512, 16, Avx256, VELOBENCH_ISA_AVX512, "prefer-vector-width=512",                  \
   "AVX-512 F/VL/BW/DQ: 16 lanes in zmm, mask registers, vcompress")
#define VELOBENCH_BACKEND_avx256                                                                 \
  (Avx256, avx256, 8, Avx2, VELOBENCH_ISA_AVX512, "prefer-vector-width=256",                     \
   "AVX-512VL at 256 bits: 8 lanes in ymm with mask registers and vcompress (needs AVX-512)")
#define VELOBENCH_BACKEND_avx128                                                                 \
  (Avx128, avx128, 4, Sse, VELOBENCH_ISA_AVX512, "prefer-vector-width=128",                      \
   "AVX-512VL at 128 bits: 4 lanes in xmm with mask registers and vcompress (needs AVX-512)")

// Every backend, in the enum's order; CMake reads this line.
#define VELOBENCH_BACKEND_NAMES scalar sse avx2 avx512 avx256 avx128
// Priority order of the automatic choice, best first.
#define VELOBENCH_BACKEND_PRIORITY Avx512, Avx256, Avx2, Avx128, Sse, Scalar

#define VELOBENCH_CAT2(a, b) a##b
#define VELOBENCH_CAT(a, b) VELOBENCH_CAT2(a, b)
#define VELOBENCH_STR2(a) #a
#define VELOBENCH_STR(a) VELOBENCH_STR2(a)
#define VELOBENCH_APPLY(macro, row) macro row
// X(Id, name, lanes, next, isa, tune, what) for every backend.
#define VELOBENCH_BACKENDS(X)                                                                    \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_scalar)                                                   \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_sse)                                                      \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_avx2)                                                     \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_avx512)                                                   \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_avx256)                                                   \
  VELOBENCH_APPLY(X, VELOBENCH_BACKEND_avx128)
// Columns of one backend's row, by name: VELOBENCH_BACKEND_ID(avx2) is Avx2.
#define VELOBENCH_ROW_ID_(Id, name, lanes, next, isa, tune, what) Id
#define VELOBENCH_ROW_LANES_(Id, name, lanes, next, isa, tune, what) lanes
#define VELOBENCH_BACKEND_ID(name) VELOBENCH_APPLY(VELOBENCH_ROW_ID_, VELOBENCH_CAT(VELOBENCH_BACKEND_, name))
#define VELOBENCH_BACKEND_LANES(name) VELOBENCH_APPLY(VELOBENCH_ROW_LANES_, VELOBENCH_CAT(VELOBENCH_BACKEND_, name))
