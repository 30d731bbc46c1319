#pragma once
// VELO-PIX detector geometry (LHCb Upgrade 1): 52 modules of 4 sensors, each sensor 3 chips of
// 256 x 256 pixels (768 columns x 256 rows), pixels 55 um square except the elongated columns
// at chip borders. Units: mm. Indexing lives here and nowhere else:
//   sensor s (0..207) belongs to module s / 4; module m (0..51) to plane m / 2 (26 planes,
//   each a pair of left and right modules at slightly different z).
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

namespace velobench {

inline constexpr int kNumModules = 52;
inline constexpr int kNumSensors = 208;
inline constexpr int kSensorsPerModule = 4;
inline constexpr int kNumPlanes = 26;
inline constexpr int kSensorColumns = 768;
inline constexpr int kSensorRows = 256;
inline constexpr int kChipColumns = 256;
inline constexpr float kPixelSize = 0.055f;  // mm

constexpr int moduleOfSensor(int sensor) { return sensor / kSensorsPerModule; }
constexpr int planeOfModule(int module) { return module / 2; }
constexpr int firstSensorOfModule(int module) { return module * kSensorsPerModule; }

struct Point3 {
  float x, y, z;
};

struct SensorTransform {
  std::array<float, 9> matrix;       // row-major M, global = M * local + T: the file's rotation,
                                     // plus the sensor's offset map when one is applied
  std::array<float, 3> translation;  // mm
  std::array<float, 9> inverse;      // M^-1: the transpose while M is a rotation

  Point3 toGlobal(float localX, float localY) const {
    const auto& r = matrix;
    return {r[0] * localX + r[1] * localY + translation[0], r[3] * localX + r[4] * localY + translation[1],
            r[6] * localX + r[7] * localY + translation[2]};
  }
};

struct SensorOffsetMap;

class VeloGeometry {
public:
  // Loads the Allen-format geometry file; refuses a wrong-sized or truncated file with an
  // InputError naming the file, the expected and the actual size.
  static VeloGeometry load(const std::string& path);

  static constexpr std::size_t kFileSize =
      8 + 4 * kNumModules + 8 + 4 * kSensorColumns + 8 + 4 * kSensorColumns + 16 + 4 * kNumSensors * 12;

  float moduleZ(int module) const { return m_moduleZ[module]; }
  float columnLocalX(int column) const { return m_localX[column]; }
  float columnPitch(int column) const { return m_xPitch[column]; }
  const SensorTransform& sensor(int s) const { return m_sensors[s]; }

  // Cluster centroid in pixel units (mean column cx + fx, mean row cy + fy) to sensor-local mm,
  // as LHCb's VELO clustering does: x = localX[cx] + fx * pitch[cx], y = (cy + 0.5 + fy) * 55 um.
  // Inline: the clustering calls it for every cluster.
  float localXOfColumn(float meanColumn) const {
    const int cx = std::clamp(static_cast<int>(meanColumn), 0, kSensorColumns - 1);
    return localXOfColumn(cx, meanColumn - static_cast<float>(cx));
  }
  // Same, with the whole column (0..767) and the fraction known apart.
  float localXOfColumn(int column, float fraction) const { return m_localX[column] + fraction * m_xPitch[column]; }
  static float localYOfRow(float meanRow) { return (meanRow + 0.5f) * kPixelSize; }
  // Inverse of the above for the digitiser.
  float columnOfLocalX(float localX) const;
  static float rowOfLocalY(float localY) { return localY / kPixelSize - 0.5f; }

  // This geometry with every sensor moved by its affine offset map (SensorOffsetMap.h): the frame
  // an input's positions were made in. A sensor whose map is zero keeps its transform.
  VeloGeometry withSensorOffsets(const SensorOffsetMap& offsets) const;

  Point3 localToGlobal(int sensor, float localX, float localY) const { return m_sensors[sensor].toGlobal(localX, localY); }
  Point3 globalToLocal(int sensor, Point3 global) const;  // z = distance from the sensor plane

private:
  std::array<float, kNumModules> m_moduleZ{};
  std::array<float, kSensorColumns> m_localX{};
  std::array<float, kSensorColumns> m_xPitch{};
  std::array<SensorTransform, kNumSensors> m_sensors{};
};

}  // namespace velobench
