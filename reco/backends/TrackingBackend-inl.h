// The body of every generated reco/backends/<name>.cpp: the tracking compiled for the backend
// VELOBENCH_TARGET names, and its TrackingBackend object for the dispatch (TrackingBackend.cpp).
#include "reco/Fit-inl.h"
#include "reco/Tracking-inl.h"
#include "reco/TrackingBackend.h"

namespace velobench {
extern const TrackingBackend VELOBENCH_CAT(kTracking_, VELOBENCH_TARGET);
const TrackingBackend VELOBENCH_CAT(kTracking_, VELOBENCH_TARGET) = {
    Backend::VELOBENCH_BACKEND_ID(VELOBENCH_TARGET),
    simd::VELOBENCH_TARGET::kName,
    &VELOBENCH_TARGET_NS::computePhi,
    &VELOBENCH_TARGET_NS::findTracks,
    &VELOBENCH_TARGET_NS::seedCore,
    &VELOBENCH_TARGET_NS::extendCandidates<false>,
    &VELOBENCH_TARGET_NS::fitTracks,
};
}  // namespace velobench
