#pragma once
// Validation of the digitisation: the digitiser's round trip (events/DigitisationRoundTrip.h)
// reported as `velobench info` prints it. The residual holds two parts: what the digitiser's
// choice of pixels costs, and how far the input positions sit from this geometry's pixel grid,
// a property of the input that no choice of pixels can remove. The second is the per-sensor
// offset map the importer fits; the residual left after removing it is reported beside the full
// one. `velobench info` measures the round trip on the geometry moved by the file's map (the
// frame of the input) and on the nominal one.
#include <vector>

#include "events/DigitisationRoundTrip.h"

namespace velobench {

struct DigitisationCheck : DigitisationRoundTrip {
  double recoveredFraction() const { return mcClusters ? double(recovered) / double(mcClusters) : 0.0; }
  double pixelsPerCluster() const { return recoClusters ? double(recoPixels) / double(recoClusters) : 0.0; }

  struct GridOffset {
    std::vector<float> residualsUm;  // after removing each sensor's fitted offset map
    double maxSensorOffsetUm = 0;    // largest offset the maps give at any sample
  };
  GridOffset inputGridOffset() const;
  // The largest offset `map` gives at any sample's position.
  double largestOffsetUm(const SensorOffsetMap& map) const;
};

// rms, p99 and max of a set of residuals.
struct ResidualSummary {
  double rms = 0, p99 = 0, max = 0;
};
ResidualSummary summarise(const std::vector<float>& residualsUm);

}  // namespace velobench
