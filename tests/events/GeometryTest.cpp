// The VELO geometry (events/Geometry.h): loading, transforms, sensor offsets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "events/ByteReader.h"
#include "events/Geometry.h"
#include "events/SensorOffsetMap.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(Geometry, LoadsTheVeloGeometry) {
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  EXPECT_NEAR(g.moduleZ(0), -287.5f, 1e-3);
  EXPECT_NEAR(g.columnPitch(0), 0.055f, 1e-6);
  EXPECT_GT(g.columnPitch(255), 0.055f);  // elongated pixel at the chip border
  // Local to global and back.
  for (int s : {0, 7, 101, 207}) {
    const Point3 p = g.localToGlobal(s, 12.3f, 4.5f);
    const Point3 l = g.globalToLocal(s, p);
    EXPECT_NEAR(l.x, 12.3f, 1e-4);
    EXPECT_NEAR(l.y, 4.5f, 1e-4);
    EXPECT_NEAR(l.z, 0.f, 1e-4);
  }
  EXPECT_NEAR(g.columnOfLocalX(g.localXOfColumn(300.25f)), 300.25f, 1e-3);
}

TEST(Geometry, SensorOffsetsMoveEachSensorByItsAffineMap) {
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  SensorOffsetMap offsets;
  offsets.terms[101] = {{{1.0, -0.5, 2.0}, {0.05, 0.0, -0.02}, {0.0, 0.03, 0.01}}};  // um; per mm of u; per mm of v
  const auto moved = g.withSensorOffsets(offsets);
  const float u = 12.3f, v = 4.5f;
  const Point3 p = g.localToGlobal(101, u, v), q = moved.localToGlobal(101, u, v);
  const auto o = offsets.offsetUm(101, u, v);
  EXPECT_NEAR(1000.f * (q.x - p.x), o[0], 0.1);  // float mm near z = 400 mm: 0.03 um steps
  EXPECT_NEAR(1000.f * (q.y - p.y), o[1], 0.1);
  EXPECT_NEAR(1000.f * (q.z - p.z), o[2], 0.1);
  const Point3 back = moved.globalToLocal(101, q);
  EXPECT_NEAR(back.x, u, 1e-4);
  EXPECT_NEAR(back.y, v, 1e-4);
  EXPECT_NEAR(back.z, 0.f, 1e-4);
  // Sensors without a map keep their transform exactly.
  const Point3 a = g.localToGlobal(100, u, v), b = moved.localToGlobal(100, u, v);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
}

TEST(Geometry, RefusesWrongSizeWithBothSizes) {
  auto bytes = readWholeFile(dataPath("velo_geometry.bin"));
  bytes.resize(bytes.size() - 10);
  const auto path = test::tempPath("short-geometry.bin");
  writeBytes(path, bytes);
  const auto msg = errorOf([&] { VeloGeometry::load(path); });
  EXPECT_NE(msg.find(path), std::string::npos);
  EXPECT_NE(msg.find("16376"), std::string::npos);
  EXPECT_NE(msg.find("16366"), std::string::npos);
}

TEST(Geometry, RefusesTransformsThatAreNotRotations) {
  // The file: three counted float tables (uint64 count + floats), two uint64 counts, then 208
  // sensors of 9 rotation and 3 translation floats. Damage sensor 7's rotation.
  const auto good = readWholeFile(dataPath("velo_geometry.bin"));
  std::size_t pos = 0;
  for (int table = 0; table < 3; ++table) {
    std::uint64_t n = 0;
    std::memcpy(&n, good.data() + pos, 8);
    pos += 8 + 4 * n;
  }
  pos += 16;
  const std::size_t sensor7 = pos + 7 * 12 * 4;
  const auto path = test::tempPath("bad-geometry.bin");
  const auto refusedWith = [&](std::vector<float> rotation) {
    auto bytes = good;
    std::memcpy(bytes.data() + sensor7, rotation.data(), 9 * 4);
    writeBytes(path, bytes);
    return errorOf([&] { VeloGeometry::load(path); });
  };
  EXPECT_EQ(refusedWith({1, 0, 0, 0, 1, 0, 0, 0, 1}), "");  // a rotation: read
  EXPECT_NE(refusedWith({0, 0, 0, 0, 0, 0, 0, 0, 0}).find("sensor 7"), std::string::npos);
  EXPECT_NE(refusedWith({std::nanf(""), 0, 0, 0, 1, 0, 0, 0, 1}).find("not a finite rotation"), std::string::npos);
  EXPECT_NE(refusedWith({2, 0, 0, 0, 1, 0, 0, 0, 1}).find("sensor 7"), std::string::npos);  // scaled
}
