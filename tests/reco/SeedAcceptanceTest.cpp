// Seeds taken best first (reco/SeedAcceptance.h): the key sort and the taking in increasing
// scatter while the hits are free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "reco/SeedAcceptance.h"

using namespace velobench;

namespace {
// Keys as acceptSeedsBestFirst makes them: a high half from `high`, the input index below.
std::vector<std::uint64_t> indexedKeys(const std::vector<std::uint32_t>& high) {
  std::vector<std::uint64_t> keys(high.size());
  for (std::size_t i = 0; i < high.size(); ++i) keys[i] = std::uint64_t(high[i]) << 32 | std::uint32_t(i);
  return keys;
}
}  // namespace

TEST(SortByHighHalf, GivesStdSortsOrderAboveAndBelowTheRadixThreshold) {
  std::mt19937 rng(11);
  std::vector<std::vector<std::uint32_t>> cases;
  // Every size around the threshold and a plane's worth; spread values, values on a coarse grid
  // (ties, broken by the index), values differing only in the low byte or only in the top byte
  // (passes skipped), and one value.
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(2), kRadixSortFrom - 1, kRadixSortFrom,
                        kRadixSortFrom + 1, std::size_t(700)}) {
    std::vector<std::uint32_t> v(n);
    for (auto& x : v) x = static_cast<std::uint32_t>(rng());
    cases.push_back(v);
  }
  {
    std::uniform_int_distribution<std::uint32_t> g(0, 12);
    std::vector<std::uint32_t> v(500);
    for (auto& x : v) x = 0x9A000000u + g(rng) * 0x01010101u;
    cases.push_back(v);
  }
  {
    std::vector<std::uint32_t> v(300), w(300);
    for (auto& x : v) x = 0xBE123400u | (rng() & 0xFFu);
    for (auto& x : w) x = (rng() & 0xFF000000u) | 0x00345678u;
    cases.push_back(v);
    cases.push_back(w);
  }
  cases.push_back(std::vector<std::uint32_t>(200, 0xC0FFEE00u));
  std::vector<std::uint64_t> scratch;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    auto keys = indexedKeys(cases[c]);
    auto expected = keys;
    std::sort(expected.begin(), expected.end());
    sortByHighHalf(keys, scratch);
    EXPECT_EQ(keys, expected) << "case " << c << " of " << cases[c].size() << " keys";
  }
}

TEST(AcceptSeedsBestFirst, TakesSeedsInIncreasingScatterWhileTheirHitsAreFree) {
  // Six P1 hits; P1 hit 1 (scatter 1) takes P0 hit 0 and P2 hit 1 first, so P1 hit 0 (scatter 2,
  // P0 hit 0) loses its P0 hit; P1 hit 2 has no triplet; P1 hit 3 (scatter 3) shares nothing.
  // P1 hits 4 and 5 tie (scatter 5) for P2 hit 2: the lower index wins.
  PlaneHits p0, p1, p2;
  for (PlaneHits* p : {&p0, &p1, &p2}) {
    p->reserve(8);
    p->n = 6;
  }
  SeedChoices c;
  c.reserve(8);
  const float scatter[] = {2.f, 1.f, kNoSeedScatter, 3.f, 5.f, 5.f};
  const std::int32_t from0[] = {0, 0, 0, 3, 4, 5}, to2[] = {0, 1, 0, 3, 2, 2};
  for (int i = 0; i < 6; ++i) {
    c.scatter[i] = scatter[i];
    c.p0[i] = from0[i];
    c.p2[i] = to2[i];
    c.accepted[i] = 1;  // stale from an earlier round: every entry is rewritten
  }
  acceptSeedsBestFirst(p0, p1, p2, c);
  const std::int32_t accepted[] = {0, 1, 0, 1, 1, 0};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(c.accepted[i], accepted[i]) << "P1 hit " << i;
  EXPECT_EQ(p1.used[0], 0);
  EXPECT_EQ(p1.used[1], 1);
  EXPECT_EQ(p0.used[0], 1);
  EXPECT_EQ(p2.used[1], 1);
  EXPECT_EQ(p2.used[0], 0);
  EXPECT_EQ(p2.used[2], 1);
  EXPECT_EQ(p0.used[5], 0);
}
