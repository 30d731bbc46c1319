#pragma once
// The forms of the compress-store (kernels/CompressStore-inl.h); each SIMD wrapper says which it
// has (hasCompressMethod, next to its compressStore).
namespace velobench {

enum class CompressMethod {
  Default,      // what the pipeline uses on this backend
  Memory,       // AVX-512 family: vcompressps straight to memory
  RegZeroed,    // AVX-512 family: zero-masked register compress + full store
  RegMerged,    // AVX-512 family: merge-masked register compress + full store
  RegMasked,    // AVX-512 family: merge-masked register compress + masked store
  Table,        // SSE / AVX2: lookup table + permute + full store
  Branchy,      // scalar: if (keep) out[n++] = v
  Branchless,   // scalar: out[n] = v; n += keep
};

inline constexpr CompressMethod kAllCompressMethods[] = {
    CompressMethod::Default, CompressMethod::Memory, CompressMethod::RegZeroed, CompressMethod::RegMerged,
    CompressMethod::RegMasked, CompressMethod::Table, CompressMethod::Branchy, CompressMethod::Branchless};

constexpr const char* compressMethodName(CompressMethod m) {
  switch (m) {
    case CompressMethod::Default: return "default";
    case CompressMethod::Memory: return "memory";
    case CompressMethod::RegZeroed: return "reg_zeroed";
    case CompressMethod::RegMerged: return "reg_merged";
    case CompressMethod::RegMasked: return "reg_masked";
    case CompressMethod::Table: return "table";
    case CompressMethod::Branchy: return "branchy";
    case CompressMethod::Branchless: return "branchless";
  }
  return "?";
}

}  // namespace velobench
