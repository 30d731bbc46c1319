// The dispatch table: one implementation object per backend, each defined in its own
// translation unit (kernels/backends/*.cpp).
#include "kernels/BackendImpl.h"

#include <stdexcept>

namespace velobench {

extern const BackendImpl kScalarImpl, kSseImpl, kAvx2Impl, kAvx512Impl, kAvx256Impl, kAvx128Impl;

const BackendImpl& backendImpl(Backend b) {
  switch (b) {
    case Backend::Scalar: return kScalarImpl;
    case Backend::Sse: return kSseImpl;
    case Backend::Avx2: return kAvx2Impl;
    case Backend::Avx512: return kAvx512Impl;
    case Backend::Avx256: return kAvx256Impl;
    case Backend::Avx128: return kAvx128Impl;
  }
  throw std::logic_error("unknown backend");
}

const char* compressMethodName(CompressMethod m) {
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
