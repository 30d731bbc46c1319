// The body of every backend translation unit: the kernels, compiled for the backend the
// including file selected, and the implementation object handed to the dispatch. Before
// including, a backend file includes its SIMD header and defines
//   VB_BACKEND_NS (kernel namespace), VB_SIMD_NS (its SIMD namespace), VB_BACKEND (enum),
//   VB_IMPL_NAME (object name), VB_MASK_REGISTERS, VB_COMPRESS_TABLE, VB_SCALAR.
#include <x86intrin.h>

#include "kernels/BackendImpl.h"

namespace velobench::VB_BACKEND_NS {
namespace s = velobench::simd::VB_SIMD_NS;
#include "kernels/FastAtan2-inl.h"
#include "kernels/CompressStore-inl.h"
#include "kernels/NearestPhi-inl.h"
#include "kernels/pipeline/Tracking-inl.h"
}  // namespace velobench::VB_BACKEND_NS

namespace velobench {
extern const BackendImpl VB_IMPL_NAME;
const BackendImpl VB_IMPL_NAME = {
    VB_BACKEND,
    velobench::simd::VB_SIMD_NS::kLanes,
    &VB_BACKEND_NS::hasCompressMethod,
    &VB_BACKEND_NS::compressSoA,
    &VB_BACKEND_NS::nearestPhiDispatch,
    &VB_BACKEND_NS::atan2Array,
    &VB_BACKEND_NS::computePhi,
    &VB_BACKEND_NS::findTracks,
    &VB_BACKEND_NS::seedCore,
    &VB_BACKEND_NS::extendCandidates,
    &VB_BACKEND_NS::closestHit,
};
}  // namespace velobench
