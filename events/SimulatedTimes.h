#pragma once
// Hit times for a sample that has none (the Upgrade 1 events), from its truth, so that the 4D
// tracking can be measured where the truth lists every particle. Each particle gets a time at its
// beam point, and each of its clusters that time plus the flight along the particle's line at
// the speed of light (events/FlightTime.h: the line through its first and last cluster, flying
// the way its eta points); a cluster of no particle gets a time of its own. The event is then
// digitised again, so that its super pixels carry the times (--hits raw). Which particles share
// a time is the model:
//   particle   every particle its own time: no two particles' hits agree but by chance
//   collision  the particles of one collision one time: the collisions found from the particles
//              that point within kPromptDoca of the beam at kSeedSlope or more (their beam points
//              known to about a millimetre), grouped by their beam points (a gap of more than
//              kCollisionGap starts the next collision); every other particle joined to the
//              nearest collision within kJoinDistance (forward particles, decay products), else
//              timed alone; as the Upgrade 2 sample gives its collisions. On the 500 shared
//              events it finds 6.4 collisions per minimum-bias crossing and 7.6 per Bs->phi phi
//              one (the Upgrade 1 nu is 7.6)
//   crossing   every particle of the event one time: the event's collisions at one time, which
//              makes random combinations of them agree as a collision's do
// The times are Gaussian with sigma (0.22 ns: the spread of the Upgrade 2 particles' times,
// events 0-4, about the luminous region's length over c), drawn from a counter-based generator
// keyed by (seed, event number, what is timed), so an event gets the same times in every run.
#include <cstdint>
#include <string>

#include "events/Digitiser.h"
#include "events/Event.h"

namespace velobench {

enum class SimulatedTimesModel { Particle, Collision, Crossing };

struct SimulatedTimes {
  SimulatedTimesModel model = SimulatedTimesModel::Collision;
  float sigma = 0.22f;  // ns
  std::uint64_t seed = 1;
};

inline constexpr float kPromptDoca = 0.3f;      // mm
inline constexpr float kSeedSlope = 0.1f;       // transverse slope, sqrt(tx^2 + ty^2)
inline constexpr float kCollisionGap = 2.0f;    // mm along the beam
inline constexpr float kJoinDistance = 10.0f;   // mm along the beam

const char* simulatedTimesModelName(SimulatedTimesModel m);  // "particle", "collision", "crossing"
bool parseSimulatedTimesModel(const std::string& name, SimulatedTimesModel* out);

// Sets the truth clusters' times as above and digitises the event again with them (its banks,
// super pixels and pixel links replaced). Returns the number of time groups (collisions, for the
// collision model).
int simulateHitTimes(Event& event, const SimulatedTimes& times, const Digitiser& digitiser);

}  // namespace velobench
