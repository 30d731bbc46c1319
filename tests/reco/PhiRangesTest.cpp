// The window search's bounds (reco/PhiRanges.h): counted from a sorted plane's block index
// (indexPhiBlocks, kernels/BlockedBounds-inl.h) on every backend, the binary searches' bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/KernelSet.h"
#include "kernels/SortedBounds.h"
#include "reco/PhiRanges.h"
#include "reco/TrackingContainers.h"
#include "tests/EveryBackend.h"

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

// Each module's bounds counted from the plane's block index (indexPhiBlocks, as the tracking's
// BlockedModuleBounds counts them) against the binary searches, at every hit's phi, beside it and
// beyond the ends; again after a removal of hits, which must index the plane anew.
TEST_P(EveryBackend, ThePlanesBlockIndexGivesTheWholeSearchsBounds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> phi(-3.14159f, 3.14159f);
  std::vector<float> first(300), second(257);
  for (auto& v : first) v = phi(rng);
  for (auto& v : second) v = std::round(phi(rng) * 20.f) / 20.f;  // ties
  PlaneHits p = planeOf(first, second);
  // A module's bounds from the plane's index, as BlockedModuleBounds takes them.
  struct Blocked {
    const KernelSet& kernels;
    const PlaneHits& p;
    int module, from, to;
    int bound(bool upper, float v) const {
      return from + kernels.blockedBound(upper, p.phi.get() + from, to - from, p.blockLastPhi.get() + p.blockFrom[module],
                                         p.blockFrom[module + 1] - p.blockFrom[module], v);
    }
    int lower(float v) const { return bound(false, v); }
    int upper(float v) const { return bound(true, v); }
  };
  int checked = 0;
  auto expectSameBounds = [&] {
    indexPhiBlocks(p);
    ASSERT_EQ(p.blocksFor, p.n);
    const int split = firstOfSecondModule(p);
    for (int m = 0; m < 2; ++m) {
      const int from = m ? split : 0, to = m ? p.n : split, blocks = p.blockFrom[m + 1] - p.blockFrom[m];
      ASSERT_EQ(blocks, (to - from) / kSortedBlock) << "module " << m;
      const WholeModuleBounds whole{p.phi.get(), from, to};
      const Blocked blocked{kernels(), p, m, from, to};
      for (int i = from - 1; i <= to; ++i) {
        const float at = i < from ? -4.f : i == to ? 4.f : p.phi[std::size_t(i)];
        for (float v : {at, std::nextafter(at, -5.f), std::nextafter(at, 5.f)}) {
          ASSERT_EQ(blocked.lower(v), whole.lower(v)) << m << " " << v;
          ASSERT_EQ(blocked.upper(v), whole.upper(v)) << m << " " << v;
          ++checked;
        }
      }
    }
  };
  expectSameBounds();
  // The windows' ranges from those bounds, for windows in increasing phi, as the tracking searches
  // them, then anywhere; some across +-pi, some wider than the circle, a few inverted (lo > hi).
  std::uniform_real_distribution<float> width(0.f, 1.5f);
  const int split = firstOfSecondModule(p);
  int wrapped = 0, nonEmpty = 0;
  for (int k = 0; k < 3000; ++k) {
    const float lo = k < 1500 ? -3.5f + 7.f * float(k) / 1500.f : phi(rng) - 0.3f, hi = lo + width(rng) - (k % 97 == 0 ? 2.f : 0.f);
    const float wide = k % 101 == 0 ? 7.f : 0.f;
    for (int m = 0; m < 2; ++m) {
      const int from = m ? split : 0, to = m ? p.n : split;
      PhiRanges whole, blocked;
      addPhiRanges(whole, p, from, to, lo, hi + wide);
      addPhiRangesWith(blocked, Blocked{kernels(), p, m, from, to}, lo, hi + wide);
      expectSameRanges(whole, blocked);
      wrapped += whole.count > 1;
      nonEmpty += whole.count > 0;
    }
  }
  EXPECT_GT(wrapped, 100);  // the windows across +-pi were tried
  EXPECT_GT(nonEmpty, 4000);
  // Every third hit removed, in order (as removeUsedHits compacts a plane).
  int k = 0;
  for (int i = 0; i < p.n; ++i)
    if (i % 3) p.phi[std::size_t(k)] = p.phi[std::size_t(i)], p.module[std::size_t(k++)] = p.module[std::size_t(i)];
  p.n = k;
  expectSameBounds();
  EXPECT_GT(checked, 3 * (557 + 371));  // three values at each hit of both passes, and beyond the ends
  // A plane not sorted by phi has no index.
  p.byPhi = false;
  indexPhiBlocks(p);
  EXPECT_EQ(p.blocksFor, -1);
}

}  // namespace
}  // namespace velobench
