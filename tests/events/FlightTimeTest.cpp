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
      const float zb = beamZ(x, y, float(z), float(tx), float(ty));
      EXPECT_NEAR(zb, zv, 1e-3);
      const TrackTime tt{zb, flightPerZ(float(tx), float(ty)), 0.f};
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
  const TrackTime tt{40.f, 1.f / kSpeedOfLight, 0.f};  // its beam point, slopes 0
  EXPECT_NEAR(tt.beamTime(15.f, t15), tt.beamTime(-10.f, tm10), 1e-6);
}

TEST(FlightTime, ALineAlongTheBeamHasItsBeamPointFarOut) {
  EXPECT_EQ(beamZ(1.f, 1.f, 100.f, 0.f, 0.f), -kMaxBeamZ);     // parallel: no closest approach
  EXPECT_EQ(beamZ(-1.f, 0.f, 100.f, 1e-4f, 0.f), kMaxBeamZ);   // 10 m downstream, clamped
  EXPECT_EQ(beamZ(1.f, 0.f, 100.f, 1e-4f, 0.f), -kMaxBeamZ);
  EXPECT_NEAR(beamZ(1.f, 0.f, 100.f, 0.01f, 0.f), 0.f, 1e-3);  // through the origin
}
