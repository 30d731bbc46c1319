// The body of every generated kernels/backends/<name>.cpp: the kernels compiled for the backend
// VELOBENCH_TARGET names, and its KernelSet object for the dispatch (kernels/KernelSet.cpp).
#include "kernels/BlockedBounds-inl.h"
#include "kernels/ClosestHit-inl.h"
#include "kernels/CompressStore-inl.h"
#include "kernels/FastAtan2-inl.h"
#include "kernels/FlaggedIndices-inl.h"
#include "kernels/HitsInBox-inl.h"
#include "kernels/HitsNearLines-inl.h"
#include "kernels/IsolatedSpWords-inl.h"
#include "kernels/KernelSet.h"
#include "kernels/NearestPhi-inl.h"
#include "kernels/SharedHitPairs-inl.h"

static_assert(velobench::simd::VELOBENCH_TARGET::kLanes == VELOBENCH_BACKEND_LANES(VELOBENCH_TARGET),
              "the SIMD wrapper and its row of simd/Targets.h disagree on the lanes");

namespace velobench {
extern const KernelSet VELOBENCH_CAT(kKernels_, VELOBENCH_TARGET);
const KernelSet VELOBENCH_CAT(kKernels_, VELOBENCH_TARGET) = {
    Backend::VELOBENCH_BACKEND_ID(VELOBENCH_TARGET),
    simd::VELOBENCH_TARGET::kLanes,
    simd::VELOBENCH_TARGET::kName,
    &VELOBENCH_TARGET_NS::hasCompressMethod,
    &VELOBENCH_TARGET_NS::compressHits,
    &VELOBENCH_TARGET_NS::nearestPhi,
    &VELOBENCH_TARGET_NS::blockedBoundOf,
    &VELOBENCH_TARGET_NS::atan2Array,
    &VELOBENCH_TARGET_NS::closestHit,
    &VELOBENCH_TARGET_NS::hitsNearLines,
    &VELOBENCH_TARGET_NS::hitsInBox,
    &VELOBENCH_TARGET_NS::hitsInCone,
    &VELOBENCH_TARGET_NS::linesPassingNearEach,
    &VELOBENCH_TARGET_NS::flaggedIndices,
    &VELOBENCH_TARGET_NS::partIsolatedSpWords,
};
}  // namespace velobench
