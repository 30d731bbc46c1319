#include "harness/FrequencyProbe.h"

#include <x86intrin.h>

#include <algorithm>
#include <cstdint>
#include <thread>

#include "harness/Clock.h"
#include "harness/Statistics.h"
#include "topology/Binding.h"

namespace velobench {

namespace {

constexpr int kAddsPerIteration = 16;

// Each function runs `iterations` x 16 dependent scalar adds (1 cycle each on every x86 core)
// and returns the TSC ticks taken; the vector classes put one independent vector instruction of
// their width and kind after every add, on 8 accumulators (each touched every 8 cycles: far
// inside any core's latency and throughput), so the vector unit is busy while the chain counts
// the cycles. (Vector adds are not used as the chain: their latency is 2 cycles on Zen 5.) The
// loop is assembly so that the compiler can neither fold the chain nor add to it; the vector
// operands start at zero (no denormal assists).
std::uint64_t chainScalar(std::uint64_t iterations) {
  std::uint64_t x = 0;
  const std::uint64_t t0 = __rdtsc();
  asm volatile(
      "1:\n\t"
      ".rept 16\n\tadd %2, %1\n\t.endr\n\t"
      "dec %0\n\tjnz 1b"
      : "+r"(iterations), "+r"(x)
      : "r"(std::uint64_t(1))
      : "cc");
  return __rdtsc() - t0;
}

#define VELOBENCH_ZERO(reg) "vpxor %%xmm" reg ", %%xmm" reg ", %%xmm" reg "\n\t"
#define VELOBENCH_ZERO_ALL VELOBENCH_ZERO("2") VELOBENCH_ZERO("3") VELOBENCH_ZERO("4") VELOBENCH_ZERO("5") VELOBENCH_ZERO("6") \
  VELOBENCH_ZERO("7") VELOBENCH_ZERO("8") VELOBENCH_ZERO("9") VELOBENCH_ZERO("10") VELOBENCH_ZERO("11")
#define VELOBENCH_CLOBBERS "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8", "xmm9", "xmm10", "xmm11", "cc"
#define VELOBENCH_STEP(op, reg, acc) "add %2, %1\n\t" op " %%" reg "2, %%" reg "3, %%" reg acc "\n\t"
#define VELOBENCH_EIGHT(op, reg)                                                                                         \
  VELOBENCH_STEP(op, reg, "4") VELOBENCH_STEP(op, reg, "5") VELOBENCH_STEP(op, reg, "6") VELOBENCH_STEP(op, reg, "7")     \
  VELOBENCH_STEP(op, reg, "8") VELOBENCH_STEP(op, reg, "9") VELOBENCH_STEP(op, reg, "10") VELOBENCH_STEP(op, reg, "11")

#define VELOBENCH_VECTOR_CHAIN(name, isa, op, reg)                                                      \
  __attribute__((target(isa))) std::uint64_t name(std::uint64_t iterations) {                          \
    std::uint64_t x = 0;                                                                                \
    const std::uint64_t t0 = __rdtsc();                                                                 \
    asm volatile(VELOBENCH_ZERO_ALL "1:\n\t" VELOBENCH_EIGHT(op, reg) VELOBENCH_EIGHT(op, reg)         \
                 "dec %0\n\tjnz 1b\n\tvzeroupper"                                                       \
                 : "+r"(iterations), "+r"(x)                                                            \
                 : "r"(std::uint64_t(1))                                                                \
                 : VELOBENCH_CLOBBERS);                                                                 \
    return __rdtsc() - t0;                                                                              \
  }

VELOBENCH_VECTOR_CHAIN(chainLight128, "avx", "vpaddd", "xmm")
VELOBENCH_VECTOR_CHAIN(chainLight256, "avx2", "vpaddd", "ymm")
VELOBENCH_VECTOR_CHAIN(chainLight512, "avx512f", "vpaddd", "zmm")
VELOBENCH_VECTOR_CHAIN(chainHeavy128, "avx,fma", "vfmadd231ps", "xmm")
VELOBENCH_VECTOR_CHAIN(chainHeavy256, "avx2,fma", "vfmadd231ps", "ymm")
VELOBENCH_VECTOR_CHAIN(chainHeavy512, "avx512f", "vfmadd231ps", "zmm")

std::uint64_t runChain(FrequencyClass c, std::uint64_t iterations) {
  switch (c) {
    case FrequencyClass::Scalar: return chainScalar(iterations);
    case FrequencyClass::Light128: return chainLight128(iterations);
    case FrequencyClass::Heavy128: return chainHeavy128(iterations);
    case FrequencyClass::Light256: return chainLight256(iterations);
    case FrequencyClass::Heavy256: return chainHeavy256(iterations);
    case FrequencyClass::Light512: return chainLight512(iterations);
    case FrequencyClass::Heavy512: return chainHeavy512(iterations);
  }
  return 1;
}

}  // namespace

const char* frequencyClassName(FrequencyClass c) {
  switch (c) {
    case FrequencyClass::Scalar: return "scalar";
    case FrequencyClass::Light128: return "128-light";
    case FrequencyClass::Heavy128: return "128-heavy";
    case FrequencyClass::Light256: return "256-light";
    case FrequencyClass::Heavy256: return "256-heavy";
    case FrequencyClass::Light512: return "512-light";
    case FrequencyClass::Heavy512: return "512-heavy";
  }
  return "?";
}

bool cpuRunsClass(FrequencyClass c) {
  switch (c) {
    case FrequencyClass::Scalar: return true;
    case FrequencyClass::Light128: return __builtin_cpu_supports("avx");
    case FrequencyClass::Heavy128: return __builtin_cpu_supports("avx") && __builtin_cpu_supports("fma");
    case FrequencyClass::Light256: return __builtin_cpu_supports("avx2");
    case FrequencyClass::Heavy256: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case FrequencyClass::Light512:
    case FrequencyClass::Heavy512: return __builtin_cpu_supports("avx512f");
  }
  return false;
}

std::vector<FrequencyClass> classesOfWidth(int bits) {
  std::vector<FrequencyClass> out;
  switch (bits) {
    case 128: out = {FrequencyClass::Light128, FrequencyClass::Heavy128}; break;
    case 256: out = {FrequencyClass::Light256, FrequencyClass::Heavy256}; break;
    case 512: out = {FrequencyClass::Light512, FrequencyClass::Heavy512}; break;
    default: out = {FrequencyClass::Scalar};
  }
  std::erase_if(out, [](FrequencyClass c) { return !cpuRunsClass(c); });
  return out;
}

double measureFrequency(FrequencyClass c, double seconds) {
  runChain(c, 2000);  // wake the unit (AVX-512 upper halves power up on first use)
  // Calibrate the iteration count to the wanted duration, then keep the fastest of 3 (the
  // others include an interruption more often than not).
  const std::uint64_t probe = 20000;
  const double ticksPerIter = double(std::max<std::uint64_t>(1, runChain(c, probe))) / double(probe);
  const auto iterations = static_cast<std::uint64_t>(std::max(1000.0, seconds * tscHz() / ticksPerIter));
  std::uint64_t best = ~std::uint64_t(0);
  for (int r = 0; r < 3; ++r) best = std::min(best, runChain(c, iterations));
  return double(iterations) * kAddsPerIteration * tscHz() / double(best);
}

nlohmann::json probeFrequencies(const std::vector<int>& cpus, double seconds, std::vector<FrequencyClass> classes) {
  if (classes.empty())
    for (FrequencyClass c : kAllFrequencyClasses)
      if (cpuRunsClass(c)) classes.push_back(c);
  nlohmann::json out;
  out["cpus"] = cpus;
  out["method"] = "dependent 1-cycle scalar adds against the TSC, with independent vector adds (light) or FMAs (heavy) of the class interleaved";
  std::vector<int> targets = cpus.empty() ? std::vector<int>{-1} : cpus;
  for (FrequencyClass c : classes) {
    std::vector<double> ghz;
    for (int cpu : targets) {
      double hz = 0;
      std::thread t([&] {
        if (cpu >= 0) bindThisThread({cpu});
        hz = measureFrequency(c, seconds);
      });
      t.join();
      ghz.push_back(hz / 1e9);
      out["ghz"][frequencyClassName(c)][cpu >= 0 ? std::to_string(cpu) : "unbound"] = hz / 1e9;
    }
    out["median_ghz"][frequencyClassName(c)] = describe(ghz).median;
  }
  return out;
}

}  // namespace velobench
