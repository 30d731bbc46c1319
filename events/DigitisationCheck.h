#pragma once
// Round trip of the digitiser: cluster the digitised banks with the reference clustering and
// compare with the MC clusters they came from. An MC cluster is recovered when exactly one
// reconstructed cluster is made of its pixels and of no others.
//
// The residual holds two parts: what the digitiser's choice of pixels costs, and how far the input
// positions sit from this geometry's pixel grid. The second is a property of the input (the velopix
// JSON positions were made with a geometry that differs from velo_geometry.bin by about a micron
// per sensor, in the plane and in z) that no choice of pixels can remove. It is measured as a
// per-sensor affine map of the residual over the sensor's local (x, y), fitted by least squares
// (9 numbers per sensor against thousands of clusters, so it takes the systematic part only), and
// the residual left after removing it is reported beside the full one. The importer fits the same
// map, digitises on the geometry moved by it (VeloGeometry::withSensorOffsets), so that pixel
// counts are chosen on the grid the input positions were made on, and stores it in the .vpev
// file; `velobench info` then measures the round trip on that moved geometry, the frame of the
// input, and on the nominal one.
#include <array>
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"
#include "events/SensorOffsetMap.h"

namespace velobench {

struct DigitisationCheck {
  std::uint64_t mcClusters = 0;
  std::uint64_t recovered = 0;
  std::uint64_t recoClusters = 0;
  std::uint64_t recoPixels = 0;
  std::vector<float> residualsUm;         // 3D distance, recovered clusters
  std::vector<float> inPlaneResidualsUm;  // its part in the sensor plane (the input's points lie up
                                          // to 1 um off the planes, ../shared/data/README.md)

  struct ResidualSample {
    int sensor;
    float u, v;           // local position of the reconstructed cluster, mm
    float d[3];           // input minus reconstructed, global, um
  };
  std::vector<ResidualSample> samples;

  void addEvent(const Event& ev, const VeloGeometry& geometry);
  double recoveredFraction() const { return mcClusters ? double(recovered) / double(mcClusters) : 0.0; }
  double pixelsPerCluster() const { return recoClusters ? double(recoPixels) / double(recoClusters) : 0.0; }

  // The least-squares map of the residual per sensor, over samples under maxResidualUm (those
  // above are clusters whose pixels could not give the position back, not the input's offset).
  SensorOffsetMap fitInputGridOffset(double maxResidualUm = 3.0) const;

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
