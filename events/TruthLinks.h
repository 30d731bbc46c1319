#pragma once
// The pixel truth links of a digitised event: which MC cluster made a pixel. A query of the event
// model, used by the digitiser's round trip (events/DigitisationRoundTrip.h) and by the
// validation (validation/TruthMatching.h).
#include <cstdint>

#include "events/Event.h"

namespace velobench {

inline constexpr std::int32_t kNoMcCluster = -1;

// The MC cluster whose pixel is `channel`, or kNoMcCluster.
std::int32_t mcClusterOfChannel(const Truth& truth, std::uint32_t channel);

}  // namespace velobench
