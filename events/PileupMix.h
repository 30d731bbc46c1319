#pragma once
// Occupancy as a variable: each event overlaid with the next K-1 of the sample (cyclically), as
// K times the collisions of one bunch crossing would give. The raw banks are merged per sensor,
// super pixels at the same address ORed (one pixel hit by two particles reads as one) and the
// isolation flags worked out again; the truth is merged too: clusters by module, every particle
// kept apart (its key offset by the event's position in the mix, its clusters renumbered), pixel
// links renumbered, a pixel that two events hit linked to the first. Validation on mixed events
// is against the merged truth. K = 1 returns the events as they are.
#include <string>
#include <vector>

#include "events/Event.h"

namespace velobench {

// Multiplier of the position in the mix added to each particle's key (keys of one sample are
// far below it).
inline constexpr std::int64_t kPileupKeyStride = std::int64_t(1) << 40;

std::vector<Event> mixPileup(const std::vector<Event>& events, int k);
// The same for a command's input: InputError (naming --pileup-mix and the input) when K is below
// 1 or above the number of events, which would overlay an event with itself.
std::vector<Event> mixPileupChecked(std::vector<Event> events, int k, const std::string& input);

// One overlay of the given events (the first's number is kept).
Event overlayEvents(const std::vector<const Event*>& parts);

}  // namespace velobench
