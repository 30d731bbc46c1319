#pragma once
// The flight time of a particle from the beam line, for comparing the times of its hits. A
// particle from the beam line reaches z after |z - zBeam| * sqrt(1 + tx^2 + ty^2) / c, where zBeam
// is its line's closest approach to the beam axis, whichever way it flies (forward or backward);
// its hits' times less that flight time, their beam times, agree. Subtracting |r|/c from the
// origin instead fails for hits near the interaction region, where the vertex (sigma_z about
// 50 mm) may lie on either side of the hit. The direction of flight is fixed once per line, at a
// reference hit (fliesForward), so that the flight time grows one way along the whole line: a
// secondary's line may pass closest to the beam between its own hits, where a per-hit
// |z - zBeam| would fold its flight back (docs/4d-tracking.md). Units: mm, ns.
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
  float zBeam = 0;       // mm
  float flightPerZ = 0;  // ns per mm of z, signed: positive for a particle flying towards +z
  float t = 0;           // ns: the mean beam time of its hits
  float beamTime(float z, float time) const { return time - (z - zBeam) * flightPerZ; }
};

// Collisions happen within this distance of z = 0 (mm): the luminous region's sigma_z is about
// 40 mm in the Upgrade 2 sample (99.9% of its pointing particles' beam points within 170 mm).
inline constexpr float kLuminousHalfLength = 200.f;

// Whether a particle on the line through z with beam point zBeam flies towards +z: away from its
// beam point, or, where that lies beyond every collision (a secondary, or a line along the beam),
// away from the interaction region.
inline bool fliesForward(float z, float zBeam) { return std::abs(zBeam) <= kLuminousHalfLength ? z >= zBeam : z >= 0.f; }

// The frame of the line through (x, y, z) with slopes tx, ty, its direction of flight judged at
// z (fliesForward); its time is not set.
inline TrackTime lineFrame(float x, float y, float z, float tx, float ty) {
  const float zb = beamZ(x, y, z, tx, ty);
  return {zb, fliesForward(z, zb) ? flightPerZ(tx, ty) : -flightPerZ(tx, ty), 0.f};
}

// The frame of a point at z with no line through it: the flight from the origin, away from it.
inline TrackTime originFrame(float z) { return {0.f, (fliesForward(z, 0.f) ? 1.f : -1.f) / kSpeedOfLight, 0.f}; }

}  // namespace velobench
