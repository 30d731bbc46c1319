// The .vpev file (events/EventFile.h, EventFile.md): round trip, corruption, truncation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "events/ByteReader.h"
#include "events/Crc32.h"
#include "events/EventFile.h"
#include "events/Digitiser.h"
#include "events/SuperPixel.h"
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

namespace {
std::string olderFile(const char* name) { return testFilePath(name); }
void putU32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void resealHeader(std::vector<std::uint8_t>& b) { putU32(b, 36, crc32(std::span(b).first(36))); }
}  // namespace

TEST(EventFile, ReadsOlderVersions) {
  // Files written by velobench before version 3 (committed as written; tests/events/data), read
  // alike by today's reader: the same banks and truth as a copy in today's version.
  for (const char* name : {"mdf-6banks-v2.vpev", "minbias-120clusters-v2.vpev"}) {
    const auto bytes = readWholeFile(olderFile(name));
    ASSERT_EQ(bytes[8], 2) << name;
    EventFileReader old(olderFile(name));
    const auto events = old.readAll();
    ASSERT_EQ(events.size(), 1u);
    const auto again = test::tempPath(std::string("v3-") + name);
    EventFileWriter w(again);
    w.add(events[0]);
    if (bytes[12] & 1) w.setSensorOffsets(old.sensorOffsets());
    w.finish();
    const auto v3 = readWholeFile(again);
    EXPECT_EQ(v3[8], kEventFileVersion);
    EXPECT_EQ(v3.size(), bytes.size() + 8);  // the two new header words
    EventFileReader r(again);
    const Event back = r.read(0);
    EXPECT_EQ(back.banks.words, events[0].banks.words);
    EXPECT_EQ(back.truth.clusters.x, events[0].truth.clusters.x);
    EXPECT_EQ(back.truth.pixelLinks.size(), events[0].truth.pixelLinks.size());
    EXPECT_EQ(r.sensorOffsets().terms, old.sensorOffsets().terms);
  }
  // Version 1 has the layout of 2 without sensor offsets; its flags must stay 0.
  auto v1 = readWholeFile(olderFile("mdf-6banks-v2.vpev"));
  ASSERT_EQ(v1[12], 0);
  v1[8] = 1;
  const auto path = test::tempPath("v1.vpev");
  writeBytes(path, v1);
  EXPECT_EQ(EventFileReader(path).readAll().size(), 1u);
  v1[12] = 1;
  writeBytes(path, v1);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); }).find("unknown header flags"), std::string::npos);
  v1[8] = 5;
  writeBytes(path, v1);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); }).find("unsupported .vpev version 5"), std::string::npos);
}

TEST(EventFile, HeaderChecksumAndReservedWords) {
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 2);
  const auto path = test::tempPath("header.vpev");
  {
    EventFileWriter w(path);
    for (const auto& e : events) w.add(e);
    w.finish();
  }
  const auto good = readWholeFile(path);
  ASSERT_EQ(EventFileReader(path).readAll().size(), 2u);
  // Any single flipped bit of the header is found (before version 3, a flipped flag bit dropped
  // the sensor offsets silently).
  for (std::size_t byte = 8; byte < 36; ++byte) {
    auto b = good;
    b[byte] ^= 0x01;
    writeBytes(path, b);
    const auto msg = errorOf([&] { EventFileReader r(path); r.readAll(); });
    EXPECT_NE(msg, "") << "bit 0 of header byte " << byte;
    if (byte >= 12) {
      EXPECT_NE(msg.find("header checksum mismatch"), std::string::npos) << msg;
    }
  }
  auto b = good;
  putU32(b, 32, 7);
  resealHeader(b);
  writeBytes(path, b);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); }).find("reserved header word is 7"), std::string::npos);
  b = good;
  putU32(b, 40 + 20, 1);  // the first record's reserved word (not under the payload's CRC)
  writeBytes(path, b);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); r.read(0); }).find("reserved record word is 1"), std::string::npos);
  // An unknown record flag, with the index checksum made to match.
  b = good;
  std::uint64_t indexAt;
  std::memcpy(&indexAt, b.data() + 24, 8);
  b[indexAt + 20] |= 0x04;
  putU32(b, b.size() - 4, crc32(std::span(b).subspan(indexAt, b.size() - 4 - indexAt)));
  writeBytes(path, b);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); }).find("unknown record flags 5"), std::string::npos);
  // The SP-times flag is version 4's: a version-3 file with it is refused.
  b[indexAt + 20] ^= 0x04 | 0x02;
  putU32(b, b.size() - 4, crc32(std::span(b).subspan(indexAt, b.size() - 4 - indexAt)));
  b[8] = 3;
  resealHeader(b);
  writeBytes(path, b);
  EXPECT_NE(errorOf([&] { EventFileReader r(path); }).find("unknown record flags 3"), std::string::npos);
}

TEST(EventFile, SuperPixelTimesRoundTrip) {
  // Clusters with times (as in the Upgrade 2 sample) give every SP the earliest time of its
  // pixels; the times travel in version 4 and are checked like the rest.
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 1);
  Event ev = events[0];
  auto& c = ev.truth.clusters;
  c.t.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) c.t[i] = 0.001f * static_cast<float>(i % 700);
  const auto geometry = VeloGeometry::load(dataPath("velo_geometry.bin"));
  Digitiser(geometry).digitise(ev);
  ASSERT_TRUE(ev.banks.hasTimes());
  ASSERT_EQ(ev.banks.spTime.size(), ev.banks.words.size());
  // Each SP's time is the least of its pixels' clusters' times (pixel links give the owners).
  std::size_t checked = 0;
  for (int s = 0; s < kNumSensors && checked < 50; ++s) {
    const auto bank = ev.banks.bank(s);
    const auto times = ev.banks.bankTimes(s);
    if (bank.empty()) continue;
    EXPECT_TRUE(std::isnan(times[0]));
    for (std::size_t k = 1; k < bank.size(); ++k, ++checked) {
      float least = 1e30f;
      for (const auto& l : ev.truth.pixelLinks)
        if (channelSensor(l.channel) == s && channelColumn(l.channel) / 2 == int(spColumn(bank[k])) &&
            channelRow(l.channel) / 4 == int(spRow(bank[k])))
          least = std::min(least, c.t[l.mcCluster]);
      EXPECT_EQ(times[k], least) << "sensor " << s << " word " << k;
    }
  }
  EXPECT_GT(checked, 0u);
  const auto path = test::tempPath("sptimes.vpev");
  {
    EventFileWriter w(path);
    w.add(ev);
    w.add(events[0]);  // one without times in the same file
    w.finish();
  }
  EventFileReader r(path);
  const Event back = r.read(0);
  EXPECT_EQ(back.banks.words, ev.banks.words);
  ASSERT_EQ(back.banks.spTime.size(), ev.banks.spTime.size());
  for (std::size_t k = 0; k < back.banks.spTime.size(); ++k)
    if (!std::isnan(ev.banks.spTime[k])) {
      EXPECT_EQ(back.banks.spTime[k], ev.banks.spTime[k]);
    }
  EXPECT_FALSE(r.read(1).banks.hasTimes());
  // A count word with a time is refused (the payload's CRC made to match).
  Event bad = ev;
  bad.banks.spTime[bad.banks.offset[100]] = 1.f;
  {
    EventFileWriter w(path);
    w.add(bad);
    w.finish();
  }
  const auto msg = errorOf([&] { EventFileReader rr(path); rr.read(0); });
  EXPECT_NE(msg.find("(a count word) is not NaN"), std::string::npos) << msg;
}

TEST(EventFile, RefusesImpossibleContent) {
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 1);
  ASSERT_GT(events[0].truth.pixelLinks.size(), 10u);
  const auto path = test::tempPath("impossible.vpev");
  {
    // Pixel links out of channel order would make the truth matching's binary search miss.
    Event ev = events[0];
    std::swap(ev.truth.pixelLinks[3], ev.truth.pixelLinks[7]);
    EventFileWriter w(path);
    w.add(ev);
    w.finish();
    const auto msg = errorOf([&] { EventFileReader r(path); r.read(0); });
    EXPECT_NE(msg.find("pixel links are not sorted by channel"), std::string::npos) << msg;
  }
  for (double offset : {1.0e6, -2.0e3, std::nan("")}) {
    // A sensor 1 m (or 2 mm) away from its nominal place is not an alignment: refused.
    SensorOffsetMap offsets;
    offsets.terms[100][1][0] = offset;
    EventFileWriter w(path);
    w.add(events[0]);
    w.setSensorOffsets(offsets);
    w.finish();
    const auto msg = errorOf([&] { EventFileReader r(path); });
    EXPECT_NE(msg.find("sensor offset out of range"), std::string::npos) << offset << ": " << msg;
  }
}
