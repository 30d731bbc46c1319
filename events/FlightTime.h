#pragma once
// The flight time of a particle from the beam line, for comparing the times of its hits. A
// particle from the beam line reaches z after |z - zBeam| * sqrt(1 + tx^2 + ty^2) / c, where zBeam
// is its line's closest approach to the beam axis, whichever way it flies (forward or backward);
// its hits' times less that flight time, their beam times, agree. Subtracting |r|/c from the
// origin instead fails for hits near the interaction region, where the vertex (sigma_z about
// 50 mm) may lie on either side of the hit. Units: mm, ns.
#include <algorithm>
#include <cmath>

namespace velobench {

inline constexpr float kSpeedOfLight = 299.792458f;  // mm/ns
// A line almost parallel to the beam has no well-defined closest approach: its beam point is
// taken this far out (mm), beyond every sensor, where the flight times' differences stay right.
inline constexpr float kMaxBeamZ = 1000.f;

// z of the closest approach to the beam axis of the line through (x, y, z) with slopes tx, ty.
inline float beamZ(float x, float y, float z, float tx, float ty) {
  const float t2 = tx * tx + ty * ty;
  if (!(t2 > 1e-12f)) return -kMaxBeamZ;
  return std::clamp(z - (x * tx + y * ty) / t2, -kMaxBeamZ, kMaxBeamZ);
}
inline float flightPerZ(float tx, float ty) { return std::sqrt(1.f + tx * tx + ty * ty) / kSpeedOfLight; }  // ns/mm

struct TrackTime {
  float zBeam = 0, flightPerZ = 0;  // mm, ns/mm
  float t = 0;                      // ns: the mean beam time of its hits
  float beamTime(float z, float time) const { return time - std::abs(z - zBeam) * flightPerZ; }
};

}  // namespace velobench
