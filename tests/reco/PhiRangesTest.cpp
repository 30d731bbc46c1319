// The window search's index ranges (reco/PhiRanges.h): searched from a hint, the same ranges as
// searched over the whole module, for windows anywhere on the circle and hints anywhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "reco/PhiRanges.h"

namespace velobench {
namespace {

// A plane of two modules with the given phis, each sorted.
PlaneHits planeOf(std::vector<float> first, std::vector<float> second) {
  std::sort(first.begin(), first.end());
  std::sort(second.begin(), second.end());
  PlaneHits p;
  p.reserve(first.size() + second.size());
  int i = 0;
  for (float phi : first) p.phi[i] = phi, p.module[i++] = 0;
  for (float phi : second) p.phi[i] = phi, p.module[i++] = 1;
  p.n = i;
  p.byPhi = true;
  return p;
}

void expectSameRanges(const PhiRanges& a, const PhiRanges& b) {
  ASSERT_EQ(a.count, b.count);
  for (int q = 0; q < a.count; ++q) {
    EXPECT_EQ(a.begin[q], b.begin[q]) << "range " << q;
    EXPECT_EQ(a.end[q], b.end[q]) << "range " << q;
  }
}

TEST(PhiRanges, FromAHintTheSameAsOverTheWholeModule) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> phi(-3.14159f, 3.14159f), width(0.f, 1.5f);
  std::vector<float> first(300), second(257);
  for (auto& v : first) v = phi(rng);
  for (auto& v : second) v = std::round(phi(rng) * 20.f) / 20.f;  // ties
  const PlaneHits p = planeOf(first, second);
  const int split = firstOfSecondModule(p);
  ASSERT_EQ(split, 300);
  PhiHint hint[2] = {PhiHint::at(0), PhiHint::at(split)};
  int wrapped = 0, nonEmpty = 0;
  for (int k = 0; k < 3000; ++k) {
    // Windows in increasing phi, as the tracking searches them, then anywhere; some across +-pi,
    // some wider than the circle, a few inverted (lo > hi).
    const float lo = k < 1500 ? -3.5f + 7.f * float(k) / 1500.f : phi(rng) - 0.3f, hi = lo + width(rng) - (k % 97 == 0 ? 2.f : 0.f);
    const float wide = k % 101 == 0 ? 7.f : 0.f;
    for (int m = 0; m < 2; ++m) {
      const int from = m ? split : 0, to = m ? p.n : split;
      PhiRanges whole, fromHint;
      addPhiRanges(whole, p, from, to, lo, hi + wide);
      addPhiRanges(fromHint, p, from, to, lo, hi + wide, hint[m]);
      expectSameRanges(whole, fromHint);
      ASSERT_GE(hint[m].lower, from);
      ASSERT_LE(hint[m].upper, to);
      wrapped += whole.count > 1;
      nonEmpty += whole.count > 0;
    }
  }
  EXPECT_GT(wrapped, 100);  // the windows across +-pi were tried
  EXPECT_GT(nonEmpty, 4000);
}

}  // namespace
}  // namespace velobench
