#include "events/Geometry.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "events/ByteReader.h"
#include "events/SensorOffsetMap.h"

namespace velobench {

namespace {
template <std::size_t N>
void readCountedFloats(ByteReader& in, std::array<float, N>& out, const char* what) {
  const auto count = in.read<std::uint64_t>(what);
  if (count != N) in.fail(std::string(what) + ": expected " + std::to_string(N) + " entries, found " + std::to_string(count));
  for (auto& v : out) v = in.read<float>(what);
}
}  // namespace

VeloGeometry VeloGeometry::load(const std::string& path) {
  const auto bytes = readWholeFile(path);
  if (bytes.size() != kFileSize) {
    throwInputError(path, "wrong size for a VELO geometry file: expected " + std::to_string(kFileSize) +
                              " bytes, found " + std::to_string(bytes.size()));
  }
  ByteReader in(bytes, path);
  VeloGeometry g;
  readCountedFloats(in, g.m_moduleZ, "module_zs");
  readCountedFloats(in, g.m_localX, "local_x");
  readCountedFloats(in, g.m_xPitch, "x_pitch");
  const auto nSensors = in.read<std::uint64_t>("n_sensors");
  const auto nTrans = in.read<std::uint64_t>("n_trans");
  if (nSensors != kNumSensors || nTrans != 12) in.fail("sensor transforms: expected 208 x 12");
  for (int sensor = 0; sensor < kNumSensors; ++sensor) {
    auto& s = g.m_sensors[static_cast<std::size_t>(sensor)];
    for (auto& r : s.matrix) r = in.read<float>("rotation");
    for (auto& t : s.translation) t = in.read<float>("translation");
    // A rotation: finite, each row of unit length and orthogonal to the others (to 1e-4: the
    // file stores floats); the inverse below is its transpose only then.
    bool ok = true;
    for (float v : s.matrix) ok = ok && std::isfinite(v);
    for (float v : s.translation) ok = ok && std::isfinite(v) && std::abs(v) < 1e4f;
    for (int i = 0; i < 3 && ok; ++i)
      for (int j = 0; j < 3; ++j) {
        double dot = 0;
        for (int k = 0; k < 3; ++k) dot += double(s.matrix[3 * i + k]) * s.matrix[3 * j + k];
        ok = ok && std::abs(dot - (i == j ? 1.0 : 0.0)) < 1e-4;
      }
    if (!ok) throwInputError(path, "sensor " + std::to_string(sensor) + ": the transform is not a finite rotation and translation");
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) s.inverse[3 * i + k] = s.matrix[3 * k + i];
  }
  for (float z : g.m_moduleZ)
    if (!std::isfinite(z)) throwInputError(path, "a module z is not finite");
  for (int c = 0; c < kSensorColumns; ++c) {
    if (!(g.m_xPitch[c] > 0.f) || (c > 0 && !(g.m_localX[c] > g.m_localX[c - 1])))
      throwInputError(path, "column table is not increasing at column " + std::to_string(c));
  }
  return g;
}

float VeloGeometry::columnOfLocalX(float localX) const {
  // The column whose centre is the last one at or below localX, then the fraction of its pitch.
  const auto it = std::upper_bound(m_localX.begin(), m_localX.end(), localX);
  const int cx = std::clamp(static_cast<int>(it - m_localX.begin()) - 1, 0, kSensorColumns - 1);
  return static_cast<float>(cx) + (localX - m_localX[cx]) / m_xPitch[cx];
}

VeloGeometry VeloGeometry::withSensorOffsets(const SensorOffsetMap& offsets) const {
  VeloGeometry g = *this;
  for (int s = 0; s < kNumSensors; ++s) {
    const auto& c = offsets.terms[s];  // um: constant, per mm of local x, per mm of local y
    bool zero = true;
    for (const auto& row : c)
      for (double v : row) zero = zero && v == 0.0;
    if (zero) continue;
    auto& t = g.m_sensors[s];
    std::array<double, 9> m{};
    for (int k = 0; k < 3; ++k) {
      m[3 * k + 0] = double(t.matrix[3 * k + 0]) + 1e-3 * c[1][k];
      m[3 * k + 1] = double(t.matrix[3 * k + 1]) + 1e-3 * c[2][k];
      m[3 * k + 2] = t.matrix[3 * k + 2];
      t.translation[k] = static_cast<float>(double(t.translation[k]) + 1e-3 * c[0][k]);
    }
    // The inverse by cofactors; M stays within a few 1e-6 of a rotation, far from singular.
    const double det = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
    const std::array<double, 9> inv = {(m[4] * m[8] - m[5] * m[7]) / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
                                       (m[5] * m[6] - m[3] * m[8]) / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
                                       (m[3] * m[7] - m[4] * m[6]) / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det};
    for (int i = 0; i < 9; ++i) {
      t.matrix[i] = static_cast<float>(m[i]);
      t.inverse[i] = static_cast<float>(inv[i]);
    }
  }
  return g;
}

Point3 VeloGeometry::globalToLocal(int s, Point3 g) const {
  const auto& t = m_sensors[s];
  const auto& q = t.inverse;
  const float dx = g.x - t.translation[0], dy = g.y - t.translation[1], dz = g.z - t.translation[2];
  return {q[0] * dx + q[1] * dy + q[2] * dz, q[3] * dx + q[4] * dy + q[5] * dz, q[6] * dx + q[7] * dy + q[8] * dz};
}

}  // namespace velobench
