// The .vpev file (events/EventFile.h, EventFile.md): round trip, corruption, truncation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "events/ByteReader.h"
#include "events/EventFile.h"
#include "events/Digitiser.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

TEST(EventFile, RoundTripsAndDetectsCorruption) {
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 3);
  ASSERT_EQ(events.size(), 3u);
  const auto path = test::tempPath("roundtrip.vpev");
  EventFileWriter w(path);
  for (const auto& e : events) w.add(e);
  w.finish();
  EventFileReader r(path);
  ASSERT_EQ(r.eventCount(), 3u);
  const Event back = r.read(2);
  EXPECT_EQ(back.banks.words, events[2].banks.words);
  EXPECT_EQ(back.truth.clusters.x, events[2].truth.clusters.x);
  EXPECT_EQ(back.truth.particles.size(), events[2].truth.particles.size());
  EXPECT_EQ(back.truth.pixelLinks.size(), events[2].truth.pixelLinks.size());

  EXPECT_EQ(r.sensorOffsets().terms[5][0][0], 0.0);  // none written
  {
    // Version 1 (before sensor offsets) reads the same; its flags must stay 0.
    auto v1 = readWholeFile(path);
    v1[8] = 1;
    const auto old = test::tempPath("roundtrip-v1.vpev");
    writeBytes(old, v1);
    EXPECT_EQ(EventFileReader(old).read(2).banks.words, events[2].banks.words);
    v1[12] = 1;
    writeBytes(old, v1);
    EXPECT_NE(errorOf([&] { EventFileReader rr(old); }).find("unknown header flags"), std::string::npos);
  }

  // The sensor offsets of the input's frame travel with the file and are checked like events.
  SensorOffsetMap offsets;
  offsets.terms[5][0] = {0.5, -1.25, 0.75};
  offsets.terms[207][2] = {0.01, 0.0, -0.02};
  {
    const auto withOffsets = test::tempPath("roundtrip-offsets.vpev");
    EventFileWriter wo(withOffsets);
    for (const auto& e : events) wo.add(e);
    wo.setSensorOffsets(offsets);
    wo.finish();
    EventFileReader ro(withOffsets);
    EXPECT_EQ(ro.sensorOffsets().terms, offsets.terms);
    EXPECT_EQ(ro.read(1).banks.words, events[1].banks.words);
    auto bytes = readWholeFile(withOffsets);
    const std::size_t termAt = bytes.size() - (24 * 3 + 4) - 8 * 208 * 9 + 8 * 45;  // sensor 5's first term
    bytes[termAt + 3] ^= 0x10;
    writeBytes(withOffsets, bytes);
    const auto msg = errorOf([&] { EventFileReader rr(withOffsets); });
    EXPECT_NE(msg.find("sensor offsets checksum"), std::string::npos) << msg;
    bytes[termAt + 3] ^= 0x10;
    for (std::size_t cut : {bytes.size() - 80, bytes.size() - 80 - 8 * 208 * 9, bytes.size() - 1}) {
      writeBytes(withOffsets, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + cut));
      EXPECT_NE(errorOf([&] { EventFileReader rr(withOffsets); rr.readAll(); }), "") << "cut at " << cut;
    }
  }

  const auto good = readWholeFile(path);
  auto flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  writeBytes(path, flipped);
  auto msg = errorOf([&] { EventFileReader rr(path); rr.readAll(); });
  EXPECT_NE(msg.find("checksum"), std::string::npos) << msg;
  for (std::size_t cut : {std::size_t(0), std::size_t(10), std::size_t(40), good.size() / 3, good.size() - 1}) {
    writeBytes(path, std::vector<std::uint8_t>(good.begin(), good.begin() + cut));
    EXPECT_NE(errorOf([&] { EventFileReader rr(path); rr.readAll(); }), "") << "cut at " << cut;
  }
}

TEST(EventFile, RefusesNonFiniteTruth) {
  // A NaN in a stored particle (from a damaged or crafted file) is refused on reading, so it never
  // reaches the validator's eta and docaz bins.
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 1);
  ASSERT_FALSE(events[0].truth.particles.empty());
  events[0].truth.particles[0].eta = std::nanf("");
  const auto path = test::tempPath("nan.vpev");
  {
    EventFileWriter w(path);
    w.add(events[0]);
    w.finish();
  }
  const std::string msg = errorOf([&] {
    EventFileReader r(path);
    r.read(0);
  });
  EXPECT_NE(msg.find("not finite"), std::string::npos) << msg;
}
