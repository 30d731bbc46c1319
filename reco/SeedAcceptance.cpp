#include "reco/SeedAcceptance.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>

namespace velobench {

namespace {
// The bits of a float (not NaN) as an unsigned integer in the floats' order: negatives flipped
// whole, positives above them.
std::uint32_t orderedBits(float f) {
  const auto u = std::bit_cast<std::uint32_t>(f);
  return (u & 0x80000000u) ? ~u : u | 0x80000000u;
}
}  // namespace

void sortByHighHalf(std::span<std::uint64_t> keys, std::vector<std::uint64_t>& scratch) {
  const std::size_t n = keys.size();
  if (n < kRadixSortFrom) {
    std::sort(keys.begin(), keys.end());
    return;
  }
  std::array<std::array<std::uint32_t, 256>, 4> count{};
  for (const std::uint64_t k : keys)
    for (int d = 0; d < 4; ++d) ++count[d][(k >> (32 + 8 * d)) & 0xFFu];
  if (scratch.size() < n) scratch.resize(n);
  std::uint64_t* from = keys.data();
  std::uint64_t* to = scratch.data();
  for (int d = 0; d < 4; ++d) {
    const int shift = 32 + 8 * d;
    // A digit every key shares (the scatters' top bits mostly are) leaves the order as it is.
    if (count[d][(from[0] >> shift) & 0xFFu] == n) continue;
    std::array<std::uint32_t, 256> next;
    std::uint32_t sum = 0;
    for (int v = 0; v < 256; ++v) {
      next[v] = sum;
      sum += count[d][v];
    }
    for (std::size_t i = 0; i < n; ++i) to[next[(from[i] >> shift) & 0xFFu]++] = from[i];
    std::swap(from, to);
  }
  if (from != keys.data()) std::copy(from, from + n, keys.data());
}

void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& c) {
  // Increasing scatter, ties by index, as one integer per seed (orderedBits: the floats' order;
  // + 0 makes a -0 a 0, equal to it as a float): the keys sort without the indirection of a
  // comparison through the scatter array.
  // Every key is written and the count moves by whether the hit has a seed: no branch on it.
  if (c.order.size() < std::size_t(p1.n)) c.order.resize(std::size_t(p1.n));
  std::size_t seeds = 0;
  for (int i = 0; i < p1.n; ++i) {
    c.accepted[i] = 0;
    const float s = c.scatter[i] + 0.f;
    c.order[seeds] = std::uint64_t(orderedBits(s)) << 32 | std::uint32_t(i);
    seeds += s < kNoSeedScatter;
  }
  const auto keys = std::span(c.order).first(seeds);
  sortByHighHalf(keys, c.orderScratch);
  for (const std::uint64_t key : keys) {
    const auto i = static_cast<std::int32_t>(key & 0xFFFFFFFFu);
    const std::int32_t a = c.p0[i], b = c.p2[i];
    if (p0.used[a] || p2.used[b]) continue;
    p0.used[a] = p2.used[b] = p1.used[i] = 1;
    c.accepted[i] = 1;
  }
}

}  // namespace velobench
