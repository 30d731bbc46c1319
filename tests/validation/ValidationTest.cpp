// The validation definitions of the paper (validation/Validation.h) on a hand-made event.
#include <gtest/gtest.h>
#include <limits>

#include <cmath>
#include <set>

#include "validation/Validation.h"
#include "tests/TestData.h"

using namespace velobench;
using namespace velobench::test;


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

// The text table: a category with reconstructible particles gets its rate in %, one without
// (From B on this event: its particles are not long) a dash, not a 0.00 that reads as measured;
// every column of a row starts where its title does.
TEST(Validation, TextTableDashesACategoryWithNothingReconstructible) {
  const Truth t = handMadeTruth();
  const std::vector<std::vector<std::int32_t>> tracks = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {30, 31, 32, 33, 34, 35, 36, 37}};
  Validator v;
  v.addEvent(t, tracks);
  const std::string text = toText(v.result());
  auto lineOf = [&](const std::string& start) {
    const std::size_t at = text.find("\n  " + start);
    if (at == std::string::npos) return std::string();
    return text.substr(at + 1, text.find('\n', at + 1) - at - 1);
  };
  const std::string titles = lineOf("  "), efficiency = lineOf("efficiency (%)"), first3 = lineOf("hit efficiency, first 3 (%)");
  ASSERT_FALSE(efficiency.empty()) << text;
  ASSERT_FALSE(first3.empty()) << text;
  // Velo: 2 of the 3 reconstructible particles (0 and 5) found.
  const std::size_t veloEnd = titles.find("Velo") + 4, fromBEnd = titles.find("From B") + 6;
  ASSERT_NE(titles.find("From B"), std::string::npos) << text;
  EXPECT_EQ(efficiency.substr(veloEnd - 5, 5), "66.67") << text;
  EXPECT_EQ(efficiency.substr(fromBEnd - 1, 1), "-") << text;
  EXPECT_EQ(efficiency.find(" 0.00"), std::string::npos) << text;
  EXPECT_EQ(first3.substr(veloEnd - 6, 6), "100.00") << text;
  EXPECT_EQ(first3.size(), efficiency.size()) << text;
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

TEST(Validation, NonFiniteValuesFallOutsideEveryBin) {
  BinnedEfficiency b{{0.0, 1.0, 2.0}};
  for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 2.0, -0.5}) b.fill(v, true);
  b.fill(0.5, true);
  EXPECT_EQ(b.reconstructible[0] + b.reconstructible[1], 1u);
}

TEST(Validation, FakesOfUnlistedClustersAreCountedApart) {
  // Clusters 40..42 belong to no listed particle (a sample listing only particles of 4 hits or
  // more leaves a 3-hit particle out): their track is a fake, counted apart as well.
  Truth t = handMadeTruth();
  for (int i = 40; i < 43; ++i) {
    t.clusters.x.push_back(float(i));
    t.clusters.y.push_back(0.f);
    t.clusters.z.push_back(float(i));
  }
  std::fill(t.clusters.modulePrefix.begin() + 1, t.clusters.modulePrefix.end(), 43u);
  const std::vector<std::vector<std::int32_t>> tracks = {
      {0, 1, 2, 3, 4, 5, 6, 7, 8, 9},  // particle 0
      {40, 41, 42},                    // unlisted clusters only
      {40, 41, 10},                    // a fake with a listed cluster: not counted apart
  };
  Validator v;
  v.addEvent(t, tracks);
  EXPECT_EQ(v.result().fakes, 2u);
  EXPECT_EQ(v.result().unlistedFakes, 1u);
  EXPECT_DOUBLE_EQ(v.result().fakeRate(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(v.result().listedFakeRate(), 1.0 / 2.0);
  EXPECT_FALSE(v.result().hasTimes);
}

TEST(Validation, ParticleTimeRemovesTheFlightFromTheBeamLine) {
  // A particle from (0, 0, 50 mm) at t = 0.2 ns with slopes (0.1, 0): each cluster's time is its
  // flight from there. The one cluster with a time off by 1 ns does not move the median.
  Truth t;
  const double c = 299.792458, L = std::sqrt(1.0 + 0.01);
  for (double z : {-30.0, 0.0, 30.0, 60.0, 100.0}) {
    // A backward particle for z < 50, a forward one for z > 50: the same beam time either way.
    t.clusters.x.push_back(float(0.1 * (z - 50.0)));
    t.clusters.y.push_back(0.f);
    t.clusters.z.push_back(float(z));
    t.clusters.t.push_back(float(0.2 + std::abs(z - 50.0) * L / c));
  }
  t.clusters.t[4] += 1.f;
  McParticle p;
  p.clusters = {0, 1, 2, 3, 4};
  EXPECT_NEAR(particleTime(p, t.clusters), 0.2, 1e-5);
  t.clusters.t.clear();
  EXPECT_TRUE(std::isnan(particleTime(p, t.clusters)));
}
