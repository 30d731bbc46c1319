// Every kernel on every backend this CPU runs against a plain reference: compress-store in every
// form and field, nearest-in-phi for every N, the fast atan2's error.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "kernels/CandidateCounts.h"
#include "kernels/KernelSet.h"
#include "kernels/PaddedArray.h"
#include "kernels/SortedBounds.h"
#include "tests/EveryBackend.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;

namespace {
// Hits whose every column is a distinct function of the input index, so that a field moved with
// another hit's value, or left behind, is seen.
struct Columns {
  std::vector<float> x, y, z, phi;
  std::vector<std::int32_t> hit, module;
  explicit Columns(int n) : x(n + kSlack), y(n + kSlack), z(n + kSlack), phi(n + kSlack), hit(n + kSlack), module(n + kSlack) {}
  HitColumns view() { return {x.data(), y.data(), z.data(), phi.data(), hit.data(), module.data()}; }
  ConstHitColumns cview() const { return {x.data(), y.data(), z.data(), phi.data(), hit.data(), module.data()}; }
};

void checkCompress(const KernelSet& kernels, CompressMethod m, const std::vector<std::int32_t>& drop, bool inPlace) {
  const int n = static_cast<int>(drop.size());
  Columns in(n), out(n);
  for (int i = 0; i < n; ++i) {
    in.x[i] = float(i) + 0.5f;
    in.y[i] = -float(i);
    in.z[i] = float(i * i);
    in.phi[i] = 0.01f * float(i);
    in.hit[i] = 1000 + i;
    in.module[i] = i % 52;
  }
  Columns& dst = inPlace ? in : out;
  const int k = kernels.compressHits(m, in.cview(), drop.data(), n, dst.view());
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (!drop[i]) kept.push_back(i);
  ASSERT_EQ(k, int(kept.size())) << compressMethodName(m);
  for (int j = 0; j < k; ++j) {
    const int i = kept[j];
    ASSERT_EQ(dst.x[j], float(i) + 0.5f) << compressMethodName(m) << " hit " << j;
    ASSERT_EQ(dst.y[j], -float(i)) << compressMethodName(m);
    ASSERT_EQ(dst.z[j], float(i * i)) << compressMethodName(m);
    ASSERT_EQ(dst.phi[j], 0.01f * float(i)) << compressMethodName(m);
    ASSERT_EQ(dst.hit[j], 1000 + i) << compressMethodName(m);
    ASSERT_EQ(dst.module[j], i % 52) << compressMethodName(m);
  }
}
}  // namespace

TEST_P(EveryBackend, CompressEveryMaskOf8LanesAndSamplesOf16InEveryFieldAndInPlace) {
  for (CompressMethod m : kAllCompressMethods) {
    if (!kernels().hasCompressMethod(m)) {
      std::vector<std::int32_t> drop(4, 0);
      EXPECT_THROW(checkCompress(kernels(), m, drop, false), std::invalid_argument) << compressMethodName(m);
      continue;
    }
    for (const bool inPlace : {false, true}) {
      for (int mask = 0; mask < 256; ++mask) {
        std::vector<std::int32_t> drop(8);
        for (int b = 0; b < 8; ++b) drop[b] = (mask >> b) & 1;
        checkCompress(kernels(), m, drop, inPlace);
      }
      std::mt19937 rng(7);
      for (int s = 0; s < 300; ++s) {
        std::vector<std::int32_t> drop(16);
        const auto mask = rng() & 0xFFFF;
        for (int b = 0; b < 16; ++b) drop[b] = (mask >> b) & 1;
        checkCompress(kernels(), m, drop, inPlace);
      }
      for (int n : {0, 1, 3, 5, 7, 13, 15, 17, 100}) {  // empty input and tails shorter than a vector
        std::vector<std::int32_t> drop(n);
        for (int i = 0; i < n; ++i) drop[i] = (i * 7 + 3) % 3 == 0;
        checkCompress(kernels(), m, drop, inPlace);
      }
    }
  }
}

TEST_P(EveryBackend, NearestPhiMatchesBruteForceForEveryN) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> phi(-3.14159f, 3.14159f);
  for (int n : kCandidateCounts) {
    for (int n1 : {0, 1, 5, 37}) {
      const int n0 = 41;
      std::vector<float> p1(n1 + kSlack), p0(n0);
      for (auto& v : p1) v = phi(rng);
      for (auto& v : p0) v = phi(rng);
      std::vector<std::int32_t> out(std::size_t(std::max(n1, 1)) * n);
      kernels().nearestPhi(n, p1.data(), n1, p0.data(), n0, out.data());
      for (int i = 0; i < n1; ++i) {
        std::vector<int> order(n0);
        std::iota(order.begin(), order.end(), 0);
        auto dist = [&](int j) {
          const float d = std::fabs(p1[i] - p0[j]);
          return std::min(d, 6.28318531f - d);
        };
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist(a) < dist(b); });
        for (int k = 0; k < n; ++k) ASSERT_EQ(out[std::size_t(i) * n + k], order[k]) << "N=" << n << " hit " << i << " k " << k;
      }
    }
  }
}

// The kernel orders by keys that keep the distance to 2^-13 of itself (10 index bits for these
// 1,000 hits): distances closer than that (here 2^-18 apart) go to the lower index, farther ones
// by distance, exact ties to the lower index; fewer hits than N leave -1.
TEST_P(EveryBackend, NearestPhiTiesGoToTheLowerIndexAndMissingOnesAreMinusOne) {
  // Distances exact in floats: 2^-7 and 2^-6 from phi1 = 0.5, and 2^-7 plus one ulp of phi.
  const float phi1 = 0.5f;
  const int n0 = 1000;
  std::vector<float> p0(n0, -2.5f);  // all far
  std::vector<float> p1(1 + kSlack, phi1);
  p0[900] = 0.5078125f;                              // nearest: 2^-7
  p0[100] = std::nextafter(0.4921875f, 0.f);         // 2^-7 + 2^-25: within the key's resolution, so first
  p0[50] = 0.515625f;                                // 2^-6
  p0[700] = 0.484375f;                               // 2^-6 exactly too: after 50
  std::vector<std::int32_t> out(4);
  kernels().nearestPhi(4, p1.data(), 1, p0.data(), n0, out.data());
  EXPECT_EQ(out, (std::vector<std::int32_t>{100, 900, 50, 700}));
  std::vector<std::int32_t> few(4);
  kernels().nearestPhi(4, p1.data(), 1, p0.data(), 2, few.data());
  EXPECT_EQ(few, (std::vector<std::int32_t>{0, 1, -1, -1}));
}

TEST_P(EveryBackend, FastAtan2MaximumErrorOverTheFullRange) {
  std::vector<float> y, x;
  for (int i = 0; i < 20000; ++i) {
    const double a = -3.14159265 + 6.2831853 * i / 20000.0;
    const double r = 0.1 + 40.0 * ((i * 7919) % 1000) / 1000.0;
    x.push_back(float(r * std::cos(a)));
    y.push_back(float(r * std::sin(a)));
  }
  x.push_back(0.f), y.push_back(1.f);
  x.push_back(-1.f), y.push_back(0.f);
  std::vector<float> out(x.size() + kSlack);
  kernels().atan2(y.data(), x.data(), out.data(), int(x.size()));
  double maxErr = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    double d = std::fabs(double(out[i]) - std::atan2(double(y[i]), double(x[i])));
    d = std::min(d, 2 * M_PI - d);
    maxErr = std::max(maxErr, d);
  }
  RecordProperty("max_error_rad", std::to_string(maxErr));
  EXPECT_LT(maxErr, 2e-5);
}

TEST_P(EveryBackend, ClosestHitSkipsTheHitsItsTimeGateRefuses) {
  // Hits at z = 100 mm on the line x = 0.01 * index from the origin; the closest is the one at
  // x = 0, out of time; the gate lets through only hits near the time a particle leaving the beam
  // point at t = 0 has at z = 100 (100 mm / c = 0.334 ns), within 50 ps.
  for (int n : {3, 40}) {
    std::vector<float> x(n), y(n, 0.f), z(n, 100.f), t(n, 0.334f);
    std::vector<std::int32_t> available(n, 1);
    for (int i = 0; i < n; ++i) x[i] = 0.01f * float(i);
    t[0] = 1.f;
    const TimeGate gate{t.data(), 0.f, 0.f, 1.f / 299.792458f, 0.05f};
    EXPECT_EQ(kernels().closestHit(x.data(), y.data(), z.data(), available.data(), n, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, nullptr), 0);
    EXPECT_EQ(kernels().closestHit(x.data(), y.data(), z.data(), available.data(), n, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, &gate), 1) << n;
    std::fill(t.begin(), t.end(), 0.5f);  // every hit out of time
    EXPECT_EQ(kernels().closestHit(x.data(), y.data(), z.data(), available.data(), n, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f, &gate), -1);
  }
}

TEST_P(EveryBackend, ClosestHitIsTheBruteForceClosestAvailableWithTiesToTheLowestIndex) {
  // Hits at z = 40 mm off the line x = 0.1 z, y = -0.05 z from (1, 2, 10) by distinct multiples of
  // 0.013 mm, each position given to two hits (an exact tie whatever the rounding), a quarter of
  // the hits taken; sizes around every backend's lane count.
  std::mt19937 rng(11);
  for (int n : {1, 2, 3, 7, 16, 17, 32, 33, 65, 130}) {
    std::vector<float> x(n), y(n), z(n, 40.f);
    std::vector<std::int32_t> available(n), offset(n);
    for (int i = 0; i < n; ++i) offset[i] = i / 2;
    std::shuffle(offset.begin(), offset.end(), rng);
    for (int i = 0; i < n; ++i) {
      const float d = 0.013f * float(offset[i] + 1), angle = float(offset[i]);
      x[i] = 1.f + 0.1f * 30.f + d * std::cos(angle);
      y[i] = 2.f - 0.05f * 30.f + d * std::sin(angle);
      available[i] = rng() % 4 != 0;
    }
    for (float maxScatter : {1.f, 0.013f * 0.013f * 4.5f}) {
      int expected = -1;
      for (int i = 0; i < n; ++i)
        if (available[i] && 0.013 * (offset[i] + 1) < std::sqrt(double(maxScatter)) && (expected < 0 || offset[i] < offset[expected]))
          expected = i;
      EXPECT_EQ(kernels().closestHit(x.data(), y.data(), z.data(), available.data(), n, 1.f, 2.f, 10.f, 0.1f, -0.05f, maxScatter, nullptr),
                expected)
          << "n " << n << " cut " << maxScatter;
    }
  }
}

TEST_P(EveryBackend, HitsNearLinesAgreesWithTheClosestHitOfEachLine) {
  // Lines from points near (1, 2, 10) with slopes of up to 0.3 and hits at z = 40 to 52 mm
  // scattered around where the lines cross, so that some lines have a hit within the cut and some
  // none; each line's flag must be whether closestHit, with every hit available, finds one. Line
  // and hit counts around every backend's lane count, and no hits at all.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  for (int nLines : {1, 7, 16, 17, 33}) {
    for (int nHits : {0, 1, 5, 40}) {
      std::vector<float> lx(nLines), ly(nLines), lz(nLines), tx(nLines), ty(nLines), x(nHits), y(nHits), z(nHits);
      for (int i = 0; i < nLines; ++i) lx[i] = 1.f + unit(rng), ly[i] = 2.f + unit(rng), lz[i] = 10.f, tx[i] = 0.3f * unit(rng), ty[i] = 0.3f * unit(rng);
      for (int j = 0; j < nHits; ++j) {
        const int i = j % nLines;
        z[j] = 40.f + 12.f * (unit(rng) + 1.f) / 2.f;
        x[j] = lx[i] + tx[i] * (z[j] - lz[i]) + 0.6f * unit(rng);
        y[j] = ly[i] + ty[i] * (z[j] - lz[i]) + 0.6f * unit(rng);
      }
      const std::vector<std::int32_t> available(nHits, 1);
      const float maxScatter = 0.08f;
      std::vector<std::int32_t> near(nLines, -1);
      kernels().hitsNearLines(x.data(), y.data(), z.data(), nHits, lx.data(), ly.data(), lz.data(), tx.data(), ty.data(), nLines, maxScatter,
                              near.data());
      int withHit = 0;
      for (int i = 0; i < nLines; ++i) {
        const bool expected = kernels().closestHit(x.data(), y.data(), z.data(), available.data(), nHits, lx[i], ly[i], lz[i], tx[i], ty[i],
                                                   maxScatter, nullptr) >= 0;
        EXPECT_EQ(near[i], expected ? 1 : 0) << "lines " << nLines << " hits " << nHits << " line " << i;
        withHit += expected;
      }
      if (nHits >= 40) {  // the test meets both outcomes
        EXPECT_GT(withHit, 0) << "lines " << nLines;
        if (nLines >= 16) {
          EXPECT_LT(withHit, nLines) << "lines " << nLines;
        }
      }
    }
  }
}

TEST_P(EveryBackend, BoxSearchKeepsTheHitsWithinTheWindowInBothXAndY) {
  // Hits on a 0.25 mm grid around the centre, so that some lie exactly on the window's edges
  // (kept: the overlap pairs' cut is |dx| <= window); sizes around every backend's lane count.
  const float cx = 1.f, cy = -2.f, half = 1.f;
  for (int n : {0, 1, 7, 15, 16, 17, 33, 64, 101}) {
    std::vector<float> x(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = cx + 0.25f * float(i % 11 - 5), y[i] = cy + 0.25f * float(i % 7 - 3) * (i % 2 ? 1.f : 2.f);
    std::vector<std::int32_t> out(n + kSlack), expected;
    for (int j = 0; j < n; ++j)
      if (std::abs(x[j] - cx) <= half && std::abs(y[j] - cy) <= half) expected.push_back(j);
    const int k = kernels().hitsInBox(x.data(), y.data(), n, cx, cy, half, out.data());
    EXPECT_EQ(std::vector<std::int32_t>(out.begin(), out.begin() + k), expected) << "n " << n;
    if (n >= 33) {  // the plain loop itself: the edges kept, each cut failing alone
      const auto kept = [&](int j) { return std::find(expected.begin(), expected.end(), j) != expected.end(); };
      EXPECT_TRUE(kept(12)) << "dx -1, dy +1 mm: on both edges";
      EXPECT_FALSE(kept(6)) << "dx 0.25, dy 1.5 mm";
      EXPECT_FALSE(kept(10)) << "dx 1.25, dy 0 mm";
    }
  }
}

TEST_P(EveryBackend, FlaggedIndicesAreTheSetFlagsOfTheRangeInOrder) {
  // Random flags (any value but 0 counts as set, as the selections' flags are 0 or 1), ranges
  // starting and ending off the vector boundaries and sizes around every backend's lane count; a
  // sentinel after the output's slack must stay.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> flag(-2, 2);
  for (int begin : {0, 3, 17}) {
    for (int n : {0, 1, 3, 4, 5, 8, 15, 16, 17, 31, 33, 100}) {
      std::vector<std::int32_t> flags(begin + n);
      for (auto& f : flags) f = flag(rng) > 0 ? flag(rng) + 3 : 0;
      std::vector<std::int32_t> expected;
      for (int i = begin; i < begin + n; ++i)
        if (flags[i] != 0) expected.push_back(i);
      std::vector<std::int32_t> out(n + kSlack + 1, -7);
      const int k = kernels().flaggedIndices(flags.data(), begin, begin + n, out.data());
      ASSERT_EQ(std::vector<std::int32_t>(out.begin(), out.begin() + k), expected) << "begin " << begin << " n " << n;
      EXPECT_EQ(out.back(), -7);
    }
  }
  const std::vector<std::int32_t> all(40, 1), none(40, 0);
  std::vector<std::int32_t> out(40 + kSlack);
  EXPECT_EQ(kernels().flaggedIndices(all.data(), 5, 40, out.data()), 35);
  EXPECT_EQ(out[34], 39);
  EXPECT_EQ(kernels().flaggedIndices(none.data(), 0, 40, out.data()), 0);
}

TEST_P(EveryBackend, IsolatedSpWordsArePartedInBankOrderAndTheirOrderChecked) {
  // Against the plain loop's definition: the indices of the words with bit 31 set, of the others,
  // each in order, and whether the addresses (bits 8-22) strictly increase; lengths around every
  // backend's lane count, starting past a count word that is not an SP, a sentinel past the slack.
  std::mt19937 rng(5);
  std::bernoulli_distribution half(0.5);
  for (int n : {0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 32, 33, 70}) {
    std::vector<std::uint32_t> words(n + 1);
    words[0] = 0xFFFFFFFFu;  // above every address, flagged: the first word must not be compared with it
    std::uint32_t address = 0;
    for (int k = 1; k <= n; ++k) {
      address += 1 + rng() % 3;
      words[k] = (address << 8 & 0x7FFF00u) | (rng() & 0xFFu) | (half(rng) ? 0x80000000u : 0u);
    }
    auto check = [&](const std::string& what) {
      std::vector<std::int32_t> isolated, linked;
      bool increasing = true;
      for (int k = 1; k <= n; ++k) {
        (words[k] >> 31 ? isolated : linked).push_back(k);
        if (k > 1) increasing &= (words[k] & 0x7FFF00u) > (words[k - 1] & 0x7FFF00u);
      }
      std::vector<std::int32_t> isolatedAt(n + kSlack + 1, -7), linkedAt(n + kSlack + 1, -7);
      bool got = !increasing;
      const int k = kernels().partIsolatedSpWords(words.data(), 1, n + 1, isolatedAt.data(), linkedAt.data(), &got);
      ASSERT_EQ(std::vector<std::int32_t>(isolatedAt.begin(), isolatedAt.begin() + k), isolated) << what;
      ASSERT_EQ(std::vector<std::int32_t>(linkedAt.begin(), linkedAt.begin() + (n - k)), linked) << what;
      EXPECT_EQ(got, increasing) << what;
      EXPECT_EQ(isolatedAt.back(), -7) << what;
      EXPECT_EQ(linkedAt.back(), -7) << what;
    };
    check("n " + std::to_string(n) + " in order");
    // One address out of order at each position (equal to the one before, then below it).
    for (int at = 2; at <= n; ++at) {
      const std::uint32_t kept = words[at];
      for (std::uint32_t moved : {words[at - 1] & 0x7FFF00u, (words[at - 1] & 0x7FFF00u) - 0x100u}) {
        words[at] = (kept & ~0x7FFF00u) | moved;
        check("n " + std::to_string(n) + " disordered at " + std::to_string(at));
      }
      words[at] = kept;
    }
  }
}

TEST_P(EveryBackend, SharedHitPairSearchesKeepTheHitsTheirCutsPass) {
  // Free hits spread over a plane at z = 50 mm (b) or 75 mm (a), c at the origin's side of them
  // (z = 25 mm); the plain loops below are the cuts as reco/SharedHitSeeding.h states them. Sizes
  // around every backend's lane count, so that the tails count.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> spread(-12.f, 12.f), zJitter(-0.5f, 0.5f);
  const float cx = 1.5f, cy = -2.f, cz = 25.f, slope = 0.2f, cut = 0.005f;
  for (int n : {0, 1, 3, 4, 5, 8, 15, 16, 17, 31, 33, 100}) {
    std::vector<float> x(n), y(n), z(n);
    for (int i = 0; i < n; ++i) x[i] = cx + spread(rng), y[i] = cy + spread(rng), z[i] = 50.f + zJitter(rng);
    std::vector<std::int32_t> out(n + kSlack), expected;
    // The cone of slopes dx/dz in [0.05, 0.2] and dy/dz in [-0.15, 0.05] (a track of slopes 0.15,
    // -0.05 and an opening of 0.1, cut at 0.2), tested as slopes; then the symmetric cone of the
    // slope cut alone.
    for (const auto [sx, sy, wx, wy] : {std::array<float, 4>{0.125f, -0.05f, 0.075f, 0.1f}, std::array<float, 4>{0.f, 0.f, slope, slope}}) {
      expected.clear();
      for (int j = 0; j < n; ++j) {
        const float tx = (x[j] - cx) / (z[j] - cz), ty = (y[j] - cy) / (z[j] - cz);
        if (tx >= sx - wx && tx <= sx + wx && ty >= sy - wy && ty <= sy + wy) expected.push_back(j);
      }
      const int k = kernels().hitsInCone(x.data(), y.data(), z.data(), n, cx, cy, cz, sx, sy, wx, wy, out.data());
      EXPECT_EQ(std::vector<std::int32_t>(out.begin(), out.begin() + k), expected) << "n " << n << " cone " << sx << " " << sy;
      if (n >= 31) {  // the cut both met and failed
        EXPECT_GT(expected.size(), 0u) << "n " << n;
        EXPECT_LT(expected.size(), std::size_t(n)) << "n " << n;
      }
    }

    // Plane a: every third hit on the line from b through c (off it by up to 0.06 mm at c's z,
    // inside sqrt(0.005) = 0.071), the others off it by 0.1 mm or more; b's slope from c is 0.08
    // and 0.04, within the slope cut.
    if (n == 0) continue;
    const float bx = cx + 2.f, by = cy - 1.f, bz = 50.f;
    std::vector<float> ax(n), ay(n), az(n);
    for (int i = 0; i < n; ++i) {
      az[i] = 75.f + zJitter(rng);
      const float along = (az[i] - bz) / (cz - bz);  // c's offset from b, scaled to a's plane
      const float miss = i % 3 == 0 ? 0.02f * float(i % 4) : 0.1f + 0.05f * float(i % 5);  // at c's z
      ax[i] = bx + (cx - bx) * along + miss * along;
      ay[i] = by + (cy - by) * along;
    }
    std::vector<std::int32_t> near;
    std::vector<float> nearScatter;
    for (int i = 0; i < n; ++i) {
      const float da = az[i] - bz, dc = cz - bz, ux = ax[i] - bx, uy = ay[i] - by;
      const float ex = (cx - bx) * da - ux * dc, ey = (cy - by) * da - uy * dc, r = slope * std::abs(da);
      if (ex * ex + ey * ey < cut * da * da && std::abs(ux) <= r && std::abs(uy) <= r) {
        near.push_back(i);
        nearScatter.push_back((ex * ex + ey * ey) / (da * da));
      }
    }
    // Three copies of b after the hits a in one set of arrays, over every a, over the last third,
    // over none; the kept pairs are the plain loop's, by b, then by a, each with its own b.
    for (int q = 0; q < 3; ++q) ax.push_back(bx), ay.push_back(by), az.push_back(bz);
    const std::int32_t b[3] = {n, n + 1, n + 2}, aBegin[3] = {0, 2 * n / 3, n / 2}, aEnd[3] = {n, n, n / 2};
    std::vector<std::int32_t> expectedB, expectedA;
    std::vector<float> expectedScatter;
    for (int q = 0; q < 3; ++q)
      for (std::size_t k = 0; k < near.size(); ++k)
        if (near[k] >= aBegin[q] && near[k] < aEnd[q]) {
          expectedB.push_back(b[q]);
          expectedA.push_back(near[k]);
          expectedScatter.push_back(nearScatter[k]);
        }
    const std::size_t tested = std::size_t(n + n - 2 * n / 3);
    std::vector<std::int32_t> outB(tested + kSlack), outA(tested + kSlack);
    std::vector<float> scatter(tested + kSlack);
    const int m = kernels().linesPassingNearEach(ax.data(), ay.data(), az.data(), b, aBegin, aEnd, 3, cx, cy, cz, slope, cut, outB.data(),
                                                 outA.data(), scatter.data());
    EXPECT_EQ(std::vector<std::int32_t>(outA.begin(), outA.begin() + m), expectedA) << "n " << n;
    EXPECT_EQ(std::vector<std::int32_t>(outB.begin(), outB.begin() + m), expectedB) << "n " << n;
    // The backends with FMA fuse the products into the differences, which cancel to a 30th: the
    // last bits differ.
    for (int q = 0; q < std::min(m, int(expectedScatter.size())); ++q)
      EXPECT_NEAR(scatter[q], expectedScatter[q], 1e-5f * cut) << "n " << n;
    // The ones built on the line are exactly the ones kept.
    for (int i : near) EXPECT_EQ(i % 3, 0) << "n " << n << " hit " << i;
    EXPECT_EQ(near.size(), std::size_t((n + 2) / 3)) << "n " << n;
  }
}

// Sorted arrays of every length to 70 with runs of equal values, searched for every value in
// them, between them and beyond both ends.
template <class Check>
void forSortedArraysWithTies(Check check) {
  std::mt19937 rng(7);
  for (int n = 0; n <= 70; ++n) {
    std::vector<float> a(static_cast<std::size_t>(n));
    for (auto& v : a) v = float(std::uniform_int_distribution<int>(0, n / 2 + 1)(rng)) * 0.5f - 3.f;
    std::sort(a.begin(), a.end());
    for (float v = -5.f; v <= float(n) * 0.25f + 3.f; v += 0.25f) {
      const auto lower = std::lower_bound(a.begin(), a.end(), v) - a.begin(), upper = std::upper_bound(a.begin(), a.end(), v) - a.begin();
      check(a, v, lower, upper);
    }
  }
}

TEST(SortedBounds, AreStdLowerAndUpperBoundOnSortedArraysWithTies) {
  int searched = 0;
  forSortedArraysWithTies([&](const std::vector<float>& a, float v, std::ptrdiff_t lower, std::ptrdiff_t upper) {
    const auto n = static_cast<std::ptrdiff_t>(a.size());
    ASSERT_EQ(firstNotBelow(a.data(), n, v), lower) << n << " " << v;
    ASSERT_EQ(firstAbove(a.data(), n, v), upper) << n << " " << v;
    ++searched;
  });
  EXPECT_GT(searched, 1000);
}

// The vector count from the block index: the same bounds, with the block index the tracking makes
// (indexSortedBlocks: a last value per full block) and the slack its arrays have; values past the
// ends read (slack filled with numbers below every value) must not count.
TEST_P(EveryBackend, BlockedBoundsAreStdLowerAndUpperBound) {
  int searched = 0;
  forSortedArraysWithTies([&](const std::vector<float>& a, float v, std::ptrdiff_t lower, std::ptrdiff_t upper) {
    const int n = static_cast<int>(a.size());
    std::vector<float> padded(a);
    padded.resize(a.size() + kSlack, -100.f);
    std::vector<float> last(static_cast<std::size_t>(n / kSortedBlock) + kSlack, -100.f);
    const int blocks = indexSortedBlocks(padded.data(), n, last.data());
    ASSERT_EQ(blocks, n / kSortedBlock);
    for (int b = 0; b < blocks; ++b) ASSERT_EQ(last[std::size_t(b)], a[std::size_t(b * kSortedBlock + kSortedBlock - 1)]);
    ASSERT_EQ(kernels().blockedBound(false, padded.data(), n, last.data(), blocks, v), lower) << n << " " << v;
    ASSERT_EQ(kernels().blockedBound(true, padded.data(), n, last.data(), blocks, v), upper) << n << " " << v;
    ++searched;
  });
  EXPECT_GT(searched, 1000);
}
