// The dispatch table of the tracking: one object per backend, each defined in its generated
// translation unit (reco/backends/<name>.cpp).
#include "reco/TrackingBackend.h"

namespace velobench {

#define VELOBENCH_DECLARE_(Id, name, lanes, next, isa, tune, what) extern const TrackingBackend kTracking_##name;
VELOBENCH_BACKENDS(VELOBENCH_DECLARE_)
#undef VELOBENCH_DECLARE_

const TrackingBackend& trackingBackend(Backend b) {
#define VELOBENCH_TABLE_(Id, name, lanes, next, isa, tune, what) &kTracking_##name,
  static const TrackingBackend* const table[] = {VELOBENCH_BACKENDS(VELOBENCH_TABLE_)};
#undef VELOBENCH_TABLE_
  return *table[static_cast<int>(b)];
}

}  // namespace velobench
