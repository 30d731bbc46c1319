// Beam times (events/FlightTime.h): the hits of a particle from the beam line agree on them.
#include <gtest/gtest.h>

#include <cmath>

#include "events/FlightTime.h"

using namespace velobench;

TEST(FlightTime, HitsOfOneParticleAgreeForwardAndBackward) {
  // A particle from a vertex at (0, 0, 40 mm) at t = 0.3 ns, through hits on both sides of it
  // (a backward particle's hits before the vertex in z are its own too when it flies backward).
  for (const double dir : {+1.0, -1.0}) {
    const double tx = 0.05, ty = -0.02, zv = 40.0;
    const double L = std::sqrt(1 + tx * tx + ty * ty);
    double first = 0;
    for (int k = 1; k <= 5; ++k) {
      const double z = zv + dir * 25.0 * k;
      const float x = float(tx * (z - zv)), y = float(ty * (z - zv));
      const float t = float(0.3 + std::abs(z - zv) * L / 299.792458);
      const TrackTime tt = lineFrame(x, y, float(z), float(tx), float(ty));
      EXPECT_NEAR(tt.zBeam, zv, 1e-3);
      EXPECT_EQ(tt.flightPerZ > 0, dir > 0);
      const double b = tt.beamTime(float(z), t);
      if (k == 1) first = b;
      EXPECT_NEAR(b, 0.3, 2e-6) << "dir " << dir << " hit " << k;
      EXPECT_NEAR(b, first, 2e-6);
    }
  }
}

TEST(FlightTime, TheFlightFromTheOriginFailsNearTheInteractionRegion) {
  // A particle from z = 40 mm flying backward through z = 15 and z = -10 mm: t - |r|/c differs
  // by 30 mm / c = 100 ps between its two hits, while their beam times agree.
  const double c = 299.792458;
  const float t15 = float(0.3 + 25.0 / c), tm10 = float(0.3 + 50.0 / c);
  EXPECT_NEAR((tm10 - 10.0 / c) - (t15 - 15.0 / c), 0.1, 1e-4);
  const TrackTime tt{40.f, -1.f / kSpeedOfLight, 0.f};  // its beam point, slopes 0, backward
  EXPECT_NEAR(tt.beamTime(15.f, t15), tt.beamTime(-10.f, tm10), 1e-6);
}

// A secondary: hits of a particle made at (5, 0, 100 mm) at t = 0.4 ns, flying forward with
// slopes tx, ty, at z = 125, 150, ..., 300 mm.
struct Secondary {
  double tx, ty;
  double x(double z) const { return 5.0 + tx * (z - 100.0); }
  double y(double z) const { return ty * (z - 100.0); }
  double t(double z) const { return 0.4 + (z - 100.0) * std::sqrt(1 + tx * tx + ty * ty) / 299.792458; }
  TrackTime frameAt(double z) const { return lineFrame(float(x(z)), float(y(z)), float(z), float(tx), float(ty)); }
};

TEST(FlightTime, ASecondaryPassingTheBeamBetweenItsHitsKeepsOneDirection) {
  // Flying towards the beam axis (tx < 0), its line passes closest to it at z = 200 mm, between
  // its hits. The direction judged at a hit downstream of that point, where the SIMD tracker
  // seeds (it runs from the last plane), holds along the whole line, where a per-hit
  // |z - zBeam| folds the flight back: 0.33 ns between the beam times of the hits at 150 and
  // 250 mm. Judged upstream of it, the line seems to fly backward from it.
  const Secondary s{-0.05, 0.0};
  const TrackTime tt = s.frameAt(275.0);
  EXPECT_NEAR(tt.zBeam, 200.f, 1e-3);
  EXPECT_GT(tt.flightPerZ, 0.f);
  for (double z = 125.0; z <= 300.0; z += 25.0) EXPECT_NEAR(tt.beamTime(float(z), float(s.t(z))), tt.beamTime(275.f, float(s.t(275.0))), 2e-6) << z;
  const double folded = (s.t(250.0) - 50.0 * tt.flightPerZ) - (s.t(150.0) - 50.0 * tt.flightPerZ);
  EXPECT_GT(folded, 0.3);
  EXPECT_LT(s.frameAt(150.0).flightPerZ, 0.f);
}

TEST(FlightTime, ALineWhoseBeamPointLiesBeyondEveryCollisionFliesAwayFromTheInteractionRegion) {
  // Converging slowly on the axis, its line meets it at z = 600 mm, beyond its hits: away from
  // that point would be backward; no collision happens there (kLuminousHalfLength), so forward.
  const Secondary s{-0.01, 0.0};
  for (double z = 125.0; z <= 300.0; z += 25.0) {
    const TrackTime tt = s.frameAt(z);
    EXPECT_NEAR(tt.zBeam, 600.f, 1e-2);
    EXPECT_GT(tt.flightPerZ, 0.f) << z;
    EXPECT_NEAR(tt.beamTime(float(z), float(s.t(z))), tt.beamTime(300.f, float(s.t(300.0))), 2e-6);
  }
}

TEST(FlightTime, TheDirectionIsAwayFromABeamPointInsideTheLuminousRegionElseFromItsCentre) {
  EXPECT_TRUE(fliesForward(50.f, 20.f));
  EXPECT_FALSE(fliesForward(-50.f, 20.f));  // a backward particle from z = 20 mm
  EXPECT_FALSE(fliesForward(10.f, 20.f));   // near the vertex, on its upstream side
  EXPECT_TRUE(fliesForward(10.f, -kLuminousHalfLength));
  EXPECT_TRUE(fliesForward(300.f, 600.f));   // beyond every collision: away from z = 0
  EXPECT_FALSE(fliesForward(-300.f, -600.f));
  EXPECT_FALSE(fliesForward(-100.f, kMaxBeamZ));
}

TEST(FlightTime, ALineAlongTheBeamHasItsBeamPointFarOut) {
  EXPECT_EQ(beamZ(1.f, 1.f, 100.f, 0.f, 0.f), -kMaxBeamZ);     // parallel: no closest approach
  EXPECT_EQ(beamZ(-1.f, 0.f, 100.f, 1e-4f, 0.f), kMaxBeamZ);   // 10 m downstream, clamped
  EXPECT_EQ(beamZ(1.f, 0.f, 100.f, 1e-4f, 0.f), -kMaxBeamZ);
  EXPECT_NEAR(beamZ(1.f, 0.f, 100.f, 0.01f, 0.f), 0.f, 1e-3);  // through the origin
}
