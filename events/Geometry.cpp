#include "events/Geometry.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "events/ByteReader.h"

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
  for (auto& s : g.m_sensors) {
    for (auto& r : s.rotation) r = in.read<float>("rotation");
    for (auto& t : s.translation) t = in.read<float>("translation");
  }
  for (int c = 0; c < kSensorColumns; ++c) {
    if (!(g.m_xPitch[c] > 0.f) || (c > 0 && !(g.m_localX[c] > g.m_localX[c - 1])))
      throwInputError(path, "column table is not increasing at column " + std::to_string(c));
  }
  return g;
}

float VeloGeometry::localXOfColumn(float meanColumn) const {
  const int cx = std::clamp(static_cast<int>(meanColumn), 0, kSensorColumns - 1);
  const float fx = meanColumn - static_cast<float>(cx);
  return m_localX[cx] + fx * m_xPitch[cx];
}

float VeloGeometry::columnOfLocalX(float localX) const {
  // The column whose centre is the last one at or below localX, then the fraction of its pitch.
  const auto it = std::upper_bound(m_localX.begin(), m_localX.end(), localX);
  const int cx = std::clamp(static_cast<int>(it - m_localX.begin()) - 1, 0, kSensorColumns - 1);
  return static_cast<float>(cx) + (localX - m_localX[cx]) / m_xPitch[cx];
}

Point3 VeloGeometry::localToGlobal(int s, float lx, float ly) const {
  const auto& t = m_sensors[s];
  const auto& r = t.rotation;
  return {r[0] * lx + r[1] * ly + t.translation[0], r[3] * lx + r[4] * ly + t.translation[1],
          r[6] * lx + r[7] * ly + t.translation[2]};
}

Point3 VeloGeometry::globalToLocal(int s, Point3 g) const {
  const auto& t = m_sensors[s];
  const auto& r = t.rotation;
  const float dx = g.x - t.translation[0], dy = g.y - t.translation[1], dz = g.z - t.translation[2];
  // R is a rotation: its inverse is its transpose.
  return {r[0] * dx + r[3] * dy + r[6] * dz, r[1] * dx + r[4] * dy + r[7] * dz, r[2] * dx + r[5] * dy + r[8] * dz};
}

}  // namespace velobench
