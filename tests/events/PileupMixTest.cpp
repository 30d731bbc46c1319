// The pile-up mixer (events/PileupMix.h): banks and truth of K events overlaid.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "events/EventFile.h"
#include "events/PileupMix.h"
#include "events/SuperPixel.h"
#include "events/SuperPixelMasks.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

namespace {
// Every pixel of an event's banks as (sensor, column, row).
std::set<std::tuple<int, int, int>> pixelsOf(const Event& ev) {
  std::set<std::tuple<int, int, int>> out;
  for (int s = 0; s < kNumSensors; ++s) {
    const auto bank = ev.banks.bank(s);
    for (std::size_t k = 1; k < bank.size(); ++k)
      for (int bit = 0; bit < 8; ++bit)
        if (spMask(bank[k]) & (1u << bit))
          out.emplace(s, 2 * spColumn(bank[k]) + pixelColumnInSp(bit), 4 * spRow(bank[k]) + pixelRowInSp(bit));
  }
  return out;
}
}  // namespace

TEST(PileupMix, OverlaysBanksAndTruth) {
  const auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 3);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(mixPileup(events, 1)[1].banks.words, events[1].banks.words);
  const auto mixed = mixPileup(events, 2);
  ASSERT_EQ(mixed.size(), 3u);
  const Event& m = mixed[2];  // events 2 and 0: the mix wraps around
  const Event &a = events[2], &b = events[0];
  // The pixels are the union of both events' (a shared pixel reads once).
  auto expected = pixelsOf(a);
  for (const auto& p : pixelsOf(b)) expected.insert(p);
  EXPECT_EQ(pixelsOf(m), expected);
  EXPECT_LT(pixelsOf(m).size(), pixelsOf(a).size() + pixelsOf(b).size() + 1);
  // Truth: every cluster and particle of both, particles apart, each cluster where it was.
  ASSERT_TRUE(m.hasTruth);
  EXPECT_EQ(m.truth.clusters.size(), a.truth.clusters.size() + b.truth.clusters.size());
  ASSERT_EQ(m.truth.particles.size(), a.truth.particles.size() + b.truth.particles.size());
  std::set<std::int64_t> keys;
  for (const auto& p : m.truth.particles) keys.insert(p.key);
  EXPECT_EQ(keys.size(), m.truth.particles.size());
  for (std::size_t j = 0; j < b.truth.particles.size(); ++j) {
    const auto& before = b.truth.particles[j];
    const auto& after = m.truth.particles[a.truth.particles.size() + j];
    EXPECT_EQ(after.key, before.key + kPileupKeyStride);
    ASSERT_EQ(after.clusters.size(), before.clusters.size());
    for (std::size_t h = 0; h < before.clusters.size(); ++h) {
      EXPECT_EQ(m.truth.clusters.x[after.clusters[h]], b.truth.clusters.x[before.clusters[h]]);
      EXPECT_EQ(m.truth.clusters.moduleOf(after.clusters[h]), b.truth.clusters.moduleOf(before.clusters[h]));
    }
  }
  for (int mod = 0; mod < kNumModules; ++mod)
    EXPECT_EQ(m.truth.clusters.modulePrefix[mod + 1] - m.truth.clusters.modulePrefix[mod],
              (a.truth.clusters.modulePrefix[mod + 1] - a.truth.clusters.modulePrefix[mod]) +
                  (b.truth.clusters.modulePrefix[mod + 1] - b.truth.clusters.modulePrefix[mod]));
  // Pixel links: sorted, one per pixel, each to a cluster of the mix.
  for (std::size_t k = 1; k < m.truth.pixelLinks.size(); ++k) EXPECT_LT(m.truth.pixelLinks[k - 1].channel, m.truth.pixelLinks[k].channel);
  EXPECT_EQ(m.truth.pixelLinks.size(), expected.size());
}

TEST(PileupMix, IsolationFlagsFollowTheMix) {
  // One SP alone in each event, neighbours once overlaid: isolated before, not after.
  Event a, b;
  std::array<std::vector<std::uint32_t>, kNumSensors> wa, wb;
  wa[5] = {encodeSuperPixel({0x01, 10, 20, true})};
  wb[5] = {encodeSuperPixel({0x10, 11, 20, true})};
  a.banks = makeRawBanks(wa);
  b.banks = makeRawBanks(wb);
  const Event m = overlayEvents({&a, &b});
  EXPECT_FALSE(m.hasTruth);
  const auto bank = m.banks.bank(5);
  ASSERT_EQ(bank[0], 2u);
  EXPECT_FALSE(spIsolated(bank[1]));
  EXPECT_FALSE(spIsolated(bank[2]));
  // The same address in both: one SP, the masks ORed.
  wb[5] = {encodeSuperPixel({0x10, 10, 20, true})};
  b.banks = makeRawBanks(wb);
  const Event merged = overlayEvents({&a, &b});
  const auto same = merged.banks.bank(5);
  ASSERT_EQ(same[0], 1u);
  EXPECT_EQ(spMask(same[1]), 0x11);
  EXPECT_TRUE(spIsolated(same[1]));
}

TEST(PileupMix, KeepsTheEarliestTimeOfASharedSuperPixel) {
  // SP times travel through the overlay: a shared SP takes the earlier of the two (the front end
  // time-stamps its first hit); a part without times leaves the mix without them.
  auto withPixel = [](int column, int row, float time) {
    SuperPixelMasks sps;
    sps.addPixel(7, column, row, time);
    Event ev;
    ev.banks = sps.toBanks();
    return ev;
  };
  const Event a = withPixel(20, 4, 0.5f), b = withPixel(21, 5, 0.25f), c = withPixel(100, 40, -0.125f);  // a, b: one SP
  const Event m = overlayEvents({&a, &b, &c});
  ASSERT_TRUE(m.banks.hasTimes());
  const auto bank = m.banks.bank(7);
  const auto times = m.banks.bankTimes(7);
  ASSERT_EQ(bank[0], 2u);
  EXPECT_EQ(spMask(bank[1]), 0x21u);  // pixel (0, 0) and (1, 1) of SP (10, 1)
  EXPECT_EQ(times[1], 0.25f);
  EXPECT_EQ(times[2], -0.125f);
  Event untimed;
  SuperPixelMasks plain;
  plain.addPixel(7, 20, 4);
  untimed.banks = plain.toBanks();
  EXPECT_FALSE(overlayEvents({&a, &untimed}).banks.hasTimes());
}
