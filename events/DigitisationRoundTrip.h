#pragma once
// Round trip of the digitiser: cluster the digitised banks with the reference clustering and
// pair each reconstructed cluster with the MC cluster it came from. An MC cluster is recovered
// when exactly one reconstructed cluster is made of its pixels and of no others.
//
// The importer uses it to measure the frame of its input: the velopix JSON positions were made
// with a geometry that differs from velo_geometry.bin by about a micron per sensor, in the plane
// and in z. That offset is fitted as a per-sensor affine map of the residual over the sensor's
// local (x, y), by least squares (9 numbers per sensor against thousands of clusters, so it takes
// the systematic part only); the importer digitises again on the geometry moved by it
// (VeloGeometry::withSensorOffsets), so that pixel counts are chosen on the grid the positions
// were made on, and stores it in the .vpev file. The validation of the digitisation
// (validation/DigitisationCheck.h) reports the same round trip with the offset separated out.
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"
#include "events/SensorOffsetMap.h"

namespace velobench {

struct DigitisationRoundTrip {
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

  // The least-squares map of the residual per sensor, over samples under maxResidualUm (those
  // above are clusters whose pixels could not give the position back, not the input's offset).
  SensorOffsetMap fitInputGridOffset(double maxResidualUm = 3.0) const;
};

}  // namespace velobench
