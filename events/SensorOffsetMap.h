#pragma once
// How far positions given in one frame sit from this geometry's: per sensor, an affine map from
// the local (u, v) in mm to an offset (x, y, z) in um, global axes (an alignment of the input's
// simulation against velo_geometry.bin). Fitted by DigitisationCheck from the residuals of
// digitised clusters, folded into the sensor transforms by VeloGeometry::withSensorOffsets (the
// digitiser's second pass, and every command that clusters the events), stored in the .vpev file.
#include <array>

#include "events/Geometry.h"

namespace velobench {

struct SensorOffsetMap {
  // terms[s][i][k]: term i (1, u, v) of component k; zero for a sensor without a fit.
  std::array<std::array<std::array<double, 3>, 3>, kNumSensors> terms{};
  std::array<double, 3> offsetUm(int sensor, float u, float v) const {
    const auto& c = terms[sensor];
    return {c[0][0] + c[1][0] * u + c[2][0] * v, c[0][1] + c[1][1] * u + c[2][1] * v, c[0][2] + c[1][2] * u + c[2][2] * v};
  }
};

}  // namespace velobench
