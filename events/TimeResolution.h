#pragma once
// A timing front end's resolution on the super-pixel times of digitised events. The Upgrade 2
// sample's times are MC truth, exact to the float; a detector measures each with an error. Here
// each SP's time gets a Gaussian error of sigma, drawn from a counter-based generator keyed by
// (seed, event number, SP word index), so a given event is smeared the same way whichever
// process, thread or order reads it, and the run is reproducible from the recorded seed. The
// truth (the MC clusters' times, the particles' times in validation) is left as it is.
#include <cstdint>
#include <vector>

#include "events/Event.h"

namespace velobench {

struct TimeResolution {
  float sigma = 0;            // ns; 0: the sample's times as they are
  std::uint64_t seed = 1;
  bool on() const { return sigma > 0; }
};

// The error added to the SP word `index` of event `eventNumber`: a standard normal variate.
double timeErrorOf(std::uint64_t seed, std::uint64_t eventNumber, std::uint64_t index);

// Adds sigma * timeErrorOf(...) to every SP time of the event (count words stay NaN); events
// without times are left as they are.
void smearSuperPixelTimes(Event& event, const TimeResolution& resolution);
void smearSuperPixelTimes(std::vector<Event>& events, const TimeResolution& resolution);

}  // namespace velobench
