// The MDF reader (events/MdfReader.h) on the real raw events and corrupted copies.
#include <gtest/gtest.h>

#include <cstring>

#include <cmath>
#include <set>

#include "events/ByteReader.h"
#include "events/MdfReader.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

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

TEST(Mdf, EveryEventOfTheBundledFileMatchesItsChecksum) {
  // LHCb wrote these checksums; the reader's Hash32 must reproduce each of them.
  const MdfReader r(dataPath("minbias_2018_10events.mdf"));
  EXPECT_EQ(r.eventCount(), 10u);
  EXPECT_EQ(r.eventsWithoutChecksum(), 0u);
  const auto bytes = readWholeFile(dataPath("minbias_2018_10events.mdf"));
  std::uint32_t first = 0;
  std::memcpy(&first, bytes.data() + 12, 4);
  EXPECT_EQ(mdfHash32(std::span(bytes).subspan(16, r.summary(0).size - 16)), first);
  EXPECT_EQ(mdfHash32({}), 0u);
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

  // The structural checks, on an event whose checksum word is cleared (read unverified).
  auto unchecked = good;
  for (std::size_t b = 12; b < 16; ++b) unchecked.at(b) = 0;  // event 0's checksum
  auto badMagic = unchecked;
  badMagic[20 + 28] ^= 0xFF;  // first bank magic of event 0
  writeBytes(path, badMagic);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("event 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("magic word 0xcb34"), std::string::npos) << msg;  // 0xcbcb with its low byte flipped, in hex
  EXPECT_NE(msg.find("byte offset 48"), std::string::npos) << msg;     // where the bank starts

  auto compressed = good;
  compressed[16] = 1;
  writeBytes(path, compressed);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("compressed"), std::string::npos) << msg;

  auto longBank = unchecked;
  for (int copy = 0; copy < 3; ++copy) longBank[4 * copy] -= 8;  // event 0 ends inside its last bank
  writeBytes(path, longBank);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("runs past its event"), std::string::npos) << msg;

  // A flipped payload bit under a checksum: refused, naming both values.
  auto flipped = good;
  flipped[5000] ^= 0x10;
  writeBytes(path, flipped);
  msg = errorOf([&] { MdfReader r(path); });
  EXPECT_NE(msg.find("event 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("checksum mismatch (header 0x47d32722"), std::string::npos) << msg;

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
