// Every kernel on every backend this CPU runs against a plain reference: compress-store in every
// form and field, nearest-in-phi for every N, the fast atan2's error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "kernels/CandidateCounts.h"
#include "kernels/KernelSet.h"
#include "kernels/PaddedArray.h"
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
