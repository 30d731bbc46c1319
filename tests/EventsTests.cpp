// Event model, formats, geometry, digitiser and the validation definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <set>

#include "events/ByteReader.h"
#include "validation/DigitisationCheck.h"
#include "events/Digitiser.h"
#include "events/EventFile.h"
#include "events/MdfReader.h"
#include "events/SuperPixel.h"
#include "validation/Validation.h"
#include "events/VelopixJson.h"
#include "tests/TestData.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {
void writeBytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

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

TEST(SuperPixel, EncodeDecodeAsDocumented) {
  const std::uint32_t w = encodeSuperPixel({0xA5, 63, 383, true});
  EXPECT_EQ(w, 0xA5u | (63u << 8) | (383u << 14) | (1u << 31));
  const SuperPixel sp = decodeSuperPixel(w);
  EXPECT_EQ(sp.mask, 0xA5);
  EXPECT_EQ(sp.row, 63);
  EXPECT_EQ(sp.column, 383);
  EXPECT_TRUE(sp.isolated);
  // Pixel bit 5: column 2*c + 1, row 4*r + 1.
  EXPECT_EQ(pixelColumnInSp(5), 1);
  EXPECT_EQ(pixelRowInSp(5), 1);
  const auto id = channelId(201, 700, 255);
  EXPECT_EQ(channelSensor(id), 201);
  EXPECT_EQ(channelColumn(id), 700);
  EXPECT_EQ(channelRow(id), 255);
}

TEST(Mdf, ReadsTheRealMinimumBiasFile) {
  MdfReader mdf(dataPath("minbias_2018_10events.mdf"));
  ASSERT_EQ(mdf.eventCount(), 10u);
  for (std::size_t i = 0; i < mdf.eventCount(); ++i) {
    const Event ev = mdf.vpEvent(i);
    EXPECT_EQ(ev.banks.bankCount(), 208u);
    EXPECT_GE(ev.banks.superPixelCount(), 900u);  // the data README: "1000 to 5000", 998 at least
    EXPECT_LE(ev.banks.superPixelCount(), 5100u);
  }
  EXPECT_EQ(mdf.vpEvent(0).banks.superPixelCount(), 5035u);  // counted independently with Python
}

TEST(Mdf, ReportsCorruptionWithEventAndOffset) {
  const auto good = readWholeFile(dataPath("minbias_2018_10events.mdf"));
  const auto path = test::tempPath("bad.mdf");
  auto truncated = good;
  truncated.resize(good.size() - 1000);
  writeBytes(path, truncated);
  auto msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("event 9"), std::string::npos) << msg;
  EXPECT_NE(msg.find("byte offset"), std::string::npos) << msg;

  auto badMagic = good;
  badMagic[20 + 28] ^= 0xFF;  // first bank magic of event 0
  writeBytes(path, badMagic);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("event 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("magic"), std::string::npos) << msg;

  auto compressed = good;
  compressed[16] = 1;
  writeBytes(path, compressed);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("compressed"), std::string::npos) << msg;

  auto longBank = good;
  for (int copy = 0; copy < 3; ++copy) longBank[4 * copy] -= 8;  // event 0 ends inside its last bank
  writeBytes(path, longBank);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("runs past its event"), std::string::npos) << msg;

  // Every truncation point is either read or refused; never a crash (run under ASan too).
  for (std::size_t cut = 0; cut < 4000; cut += 37) {
    std::vector<std::uint8_t> t(good.begin(), good.begin() + std::min(cut, good.size()));
    writeBytes(path, t);
    try {
      MdfReader r(path);
      EXPECT_EQ(r.eventCount(), 0u);
    } catch (const InputError&) {
    }
  }
}

TEST(VelopixJson, ImportsAndRefusesMalformed) {
  const std::string ok = R"({"module_prefix_sum":[0,1,)" + std::string([] {
    std::string s;
    for (int i = 0; i < 50; ++i) s += "1,";
    return s;
  }()) + R"(1],"x":[1.0],"y":[2.0],"z":[-287.5],"montecarlo":{"description":["key","pid","p","pt","eta","phi","isLong","isDown","hasVelo","hasUT","hasScifi","fromBeautyDecay","fromCharmDecay","fromStrangeDecay","charge","hits"],"particles":[[7,211,1000.0,100.0,3.0,0.1,1,0,1,1,1,1,0,0,1.0,[0]]]}})";
  const Event ev = parseVelopixJson(ok, "ok.json");
  ASSERT_EQ(ev.truth.clusters.size(), 1u);
  ASSERT_EQ(ev.truth.particles.size(), 1u);
  const auto& p = ev.truth.particles[0];
  EXPECT_EQ(p.pid, 211);
  EXPECT_TRUE(p.has(kIsLong));
  EXPECT_TRUE(p.has(kFromBeauty));
  EXPECT_FALSE(p.has(kFromCharm));
  EXPECT_NE(errorOf([] { parseVelopixJson("{\"x\": [1,", "broken.json"); }).find("broken.json: malformed JSON"), std::string::npos);
  EXPECT_NE(errorOf([] { parseVelopixJson("{\"x\": []}", "nokey.json"); }).find("missing key 'module_prefix_sum'"), std::string::npos);
}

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

TEST(SensorOffsets, FittedOnTwoBundledSamplesAgree) {
  // Minimum bias and Bs->phi phi are two samples of one simulation: the frames fitted at their
  // import, each on its own 100 events, must agree far better than the offsets' own size, or the
  // fit follows the events rather than the geometry they were made with.
  const auto a = EventFileReader(dataPath("bsphiphi.vpev")).sensorOffsets();
  const auto b = EventFileReader(dataPath("minbias.vpev")).sensorOffsets();
  std::vector<double> size, difference;
  for (int s = 0; s < kNumSensors; ++s)
    for (float u : {0.f, 14.f, 28.f, 42.f})
      for (float v : {0.f, 7.f, 14.f}) {
        const auto oa = a.offsetUm(s, u, v), ob = b.offsetUm(s, u, v);
        size.push_back(std::hypot(oa[0], oa[1], oa[2]));
        difference.push_back(std::hypot(oa[0] - ob[0], oa[1] - ob[1], oa[2] - ob[2]));
      }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_GT(median(size), 0.5);
  EXPECT_LT(median(difference), 0.15);
  EXPECT_LT(*std::max_element(difference.begin(), difference.end()), 1.0);
}

TEST(Digitiser, RoundTripMeetsTargetsOnBundledEvents) {
  // The foundation issue's targets: 99.5% of MC clusters back as one cluster, their positions
  // within 2 um, in the frame the input was made in (the file's sensor offsets).
  SensorOffsetMap offsets;
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 20, &offsets);
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets);
  DigitisationCheck check;
  for (const auto& ev : events) check.addEvent(ev, g);
  EXPECT_GE(check.recoveredFraction(), 0.995);
  EXPECT_LT(summarise(check.residualsUm).p99, 2.0);
  EXPECT_GT(check.largestOffsetUm(offsets), 0.5);  // the bundled Upgrade 1 events have them
  EXPECT_GT(check.pixelsPerCluster(), 1.0);
}

// A cluster placed at a chosen centroid (in pixel units of sensor 8, module 2) comes back with
// the pixel count real clusters make most likely among those that reproduce the centroid.
// `shiftUm` moves the position along global x, as an input made with another alignment would;
// `offset` moves the geometry the digitiser works on.
std::size_t digitisedPixels(float meanColumn, float meanRow, float shiftUm = 0.f, const SensorOffsetMap* offset = nullptr) {
  const auto g = VeloGeometry::load(dataPath("velo_geometry.bin"));
  const int sensor = 8;
  Point3 p = g.localToGlobal(sensor, g.localXOfColumn(meanColumn), VeloGeometry::localYOfRow(meanRow));
  p.x += 0.001f * shiftUm;
  Event ev;
  ev.hasTruth = true;
  auto& c = ev.truth.clusters;
  c.x = {p.x};
  c.y = {p.y};
  c.z = {p.z};
  for (int m = sensor / kSensorsPerModule + 1; m <= kNumModules; ++m) c.modulePrefix[m] = 1;
  const VeloGeometry moved = offset ? g.withSensorOffsets(*offset) : g;
  Digitiser(moved).digitise(ev);
  DigitisationCheck check;
  check.addEvent(ev, g);
  EXPECT_EQ(check.recovered, 1u);
  EXPECT_LT(summarise(check.residualsUm).max, 1.0 + shiftUm);
  return ev.truth.pixelLinks.size();
}

TEST(Digitiser, ChoosesTheLikelyPixelCountAmongThoseThatGiveThePosition) {
  EXPECT_EQ(digitisedPixels(100.f, 100.f), 1u);  // a pixel centre: one pixel (not a line of 3)
  EXPECT_EQ(digitisedPixels(100.5f, 100.f), 2u);
  EXPECT_EQ(digitisedPixels(100.f, 100.5f), 2u);
  // A pixel corner: a 2x2 square, as real charge sharing makes, not a pair touching diagonally.
  EXPECT_EQ(digitisedPixels(100.5f, 100.5f), 4u);
  EXPECT_EQ(digitisedPixels(100.f + 1.f / 3.f, 100.f + 1.f / 3.f), 3u);  // an L of three
}

TEST(Digitiser, ChoosesPixelsOnTheGridOfTheInputsOwnAlignment) {
  // A pixel corner moved 1.5 um off this geometry's grid: beyond the tolerance, so the 2x2 square
  // is not found; told of the offset, the digitiser finds it again.
  EXPECT_NE(digitisedPixels(100.5f, 100.5f, 1.5f), 4u);
  SensorOffsetMap offset;
  offset.terms[8][0] = {1.5, 0.0, 0.0};
  EXPECT_EQ(digitisedPixels(100.5f, 100.5f, 1.5f, &offset), 4u);
}

TEST(DigitisationCheck, SeparatesAPerSensorOffsetOfTheInputFromTheRest) {
  DigitisationCheck check;
  // Sensor 5: every residual is the same affine offset (1 um in z, a tilt in x over the sensor)
  // plus a small alternating part that no affine map of (u, v) can absorb.
  for (int i = 0; i < 400; ++i) {
    const float u = 0.1f * float(i % 20), v = 0.7f * float(i / 20);
    const float wiggle = (i % 2 ? 0.2f : -0.2f);
    check.samples.push_back({5, u, v, {0.5f + 0.3f * u + wiggle, -0.4f, 1.0f}});
    check.residualsUm.push_back(0.f);
  }
  const auto offset = check.inputGridOffset();
  ASSERT_EQ(offset.residualsUm.size(), 400u);
  const auto left = summarise(offset.residualsUm);
  EXPECT_NEAR(left.max, 0.2, 0.05);  // the fit takes a little of the wiggle (it correlates with u)
  // The largest offset the map gives: at u = 1.9, x = 0.5 + 0.57, y = -0.4, z = 1.
  EXPECT_NEAR(offset.maxSensorOffsetUm, std::sqrt(1.07 * 1.07 + 0.16 + 1.0), 0.03);
}

TEST(Digitiser, IsolationFlagMatchesNeighbours) {
  auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 2);
  for (const auto& ev : events)
    for (int s = 0; s < kNumSensors; ++s) {
      const auto b = ev.banks.bank(s);
      std::set<std::pair<int, int>> cells;
      for (std::size_t k = 1; k < b.size(); ++k) cells.insert({spColumn(b[k]), spRow(b[k])});
      for (std::size_t k = 1; k < b.size(); ++k) {
        bool neighbour = false;
        for (int dc = -1; dc <= 1; ++dc)
          for (int dr = -1; dr <= 1; ++dr)
            if ((dc || dr) && cells.count({spColumn(b[k]) + dc, spRow(b[k]) + dr})) neighbour = true;
        ASSERT_EQ(spIsolated(b[k]), !neighbour);
      }
    }
}

// Hand-made events pin each definition of the validation.
namespace {
Truth handMadeTruth() {
  Truth t;
  auto& c = t.clusters;
  for (int i = 0; i < 40; ++i) {
    c.x.push_back(float(i));
    c.y.push_back(0.f);
    c.z.push_back(float(i));
  }
  std::fill(c.modulePrefix.begin(), c.modulePrefix.end(), 40u);
  c.modulePrefix[0] = 0;
  auto particle = [&](int pid, float eta, std::vector<std::uint32_t> hits, std::uint32_t flags = kIsLong | kHasVelo) {
    McParticle p;
    p.pid = pid;
    p.eta = eta;
    p.flags = flags;
    p.clusters = std::move(hits);
    t.particles.push_back(p);
  };
  particle(211, 3.0f, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9});          // 0: found twice (a clone)
  particle(211, 3.0f, {10, 11, 12, 13, 14, 15, 16, 17, 18, 19}); // 1: 70% track, not matched
  particle(11, 3.0f, {20, 21, 22, 23});                          // 2: electron
  particle(211, 5.5f, {24, 25, 26, 27});                         // 3: outside 2 < eta < 5
  particle(211, 3.0f, {28, 29});                                 // 4: not reconstructible
  particle(211, 3.0f, {30, 31, 32, 33, 34, 35, 36, 37, 38, 39}, kHasVelo | kFromBeauty);  // 5: from B but not long
  return t;
}
}  // namespace

TEST(Validation, DefinitionsOnAHandMadeEvent) {
  const Truth t = handMadeTruth();
  std::vector<std::vector<std::int32_t>> tracks = {
      {0, 1, 2, 3, 4, 5, 6, 7, 8, 9},        // particle 0
      {0, 1, 2, 3, 4, 5, 6, 7, 28, 29},      // 8/10 = 80%: particle 0 again, a clone
      {10, 11, 12, 13, 14, 15, 16, 0, 1, 2}, // 7/10 = 70%: not more than 70%, a fake
      {20, 21, 22, 23},                      // the electron
      {24, 25, 26, 27},                      // the eta 5.5 particle
      {30, 31, 32, 33, 34, 35, 36, 37},      // particle 5: 8 of its 10 hits
  };
  Validator v;
  v.addEvent(t, tracks);
  const auto& r = v.result();
  EXPECT_EQ(r.tracks, 6u);
  EXPECT_EQ(r.fakes, 1u);
  EXPECT_DOUBLE_EQ(r.fakeRate(), 1.0 / 6.0);
  const auto& velo = r.cut[int(Category::Velo)];
  EXPECT_EQ(velo.reconstructible, 3u);  // 0, 1, 5: the electron and eta 5.5 are cut, 4 has 2 hits
  EXPECT_EQ(velo.reconstructed, 2u);
  EXPECT_EQ(velo.clones, 1u);
  EXPECT_DOUBLE_EQ(velo.cloneRate(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(velo.hitEfficiency(), (1.0 + 0.8) / 2.0);
  // Particle 5 misses its last two hits (highest z: it flies forward).
  EXPECT_DOUBLE_EQ(velo.lastHitEfficiency(), 0.5);
  EXPECT_DOUBLE_EQ(velo.first3HitEfficiency(), 1.0);
  EXPECT_EQ(r.cut[int(Category::Long)].reconstructible, 2u);
  EXPECT_EQ(r.cut[int(Category::FromB)].reconstructible, 0u);  // not long
  const auto& all = r.all[int(Category::Velo)];
  EXPECT_EQ(all.reconstructible, 5u);
  EXPECT_EQ(all.reconstructed, 4u);
}

TEST(Validation, DocazOfAStraightLine) {
  Truth t;
  for (int i = 0; i < 5; ++i) {
    t.clusters.x.push_back(0.01f * 10.0f * i);
    t.clusters.y.push_back(1.0f);
    t.clusters.z.push_back(10.0f * i);
  }
  McParticle p;
  p.clusters = {0, 1, 2, 3, 4};
  // x = 0.01 z, y = 1: the line passes over the z axis at a distance of 1 mm (where x = 0).
  EXPECT_NEAR(docaz(p, t.clusters), 1.0, 1e-4);
}
