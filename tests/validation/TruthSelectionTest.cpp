// A truth that lists only the particles of several hits (validation/TruthSelection.h), as the
// Upgrade 2 sample's does, and the fakes it makes matched against the whole list.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "validation/TruthSelection.h"
#include "validation/Validation.h"

using namespace velobench;

namespace {
// Module m holds clusters 2m and 2m + 1 (m < 12), clusters on a line along z.
Truth twoClustersPerModule() {
  Truth t;
  auto& c = t.clusters;
  for (int i = 0; i < 24; ++i) {
    c.x.push_back(0.1f * float(i));
    c.y.push_back(0.f);
    c.z.push_back(10.f * float(i / 2));
  }
  for (int m = 0; m <= kNumModules; ++m) c.modulePrefix[m] = std::uint32_t(std::min(2 * m, 24));
  t.pixelLinks = {{7u, 3u}, {9u, 5u}};
  auto particle = [&](std::vector<std::uint32_t> clusters) {
    McParticle p;
    p.pid = 211;
    p.eta = 3.f;
    p.flags = kIsLong | kHasVelo;
    p.clusters = std::move(clusters);
    t.particles.push_back(p);
  };
  particle({0, 2, 4, 6});      // 0: 4 clusters on 4 modules
  particle({8, 10, 12});       // 1: 3 clusters on 3 modules
  particle({14, 15, 16, 18});  // 2: 4 clusters on 3 modules (two on module 7)
  particle({1, 3, 5, 7, 9});   // 3: 5 clusters on 5 modules
  return t;
}
}  // namespace

TEST(TruthSelection, KeepsOnlyParticlesOfEnoughClustersOnEnoughModules) {
  const Truth t = twoClustersPerModule();
  EXPECT_EQ(moduleCount(t.particles[2], t.clusters), 3);
  EXPECT_EQ(moduleCount(t.particles[3], t.clusters), 5);
  const Truth four = particlesOfAtLeast(t, 4);
  ASSERT_EQ(four.particles.size(), 2u);
  EXPECT_EQ(four.particles[0].clusters, t.particles[0].clusters);
  EXPECT_EQ(four.particles[1].clusters, t.particles[3].clusters);
  EXPECT_EQ(four.clusters.x, t.clusters.x);  // the clusters and links stay: only the list shortens
  EXPECT_EQ(four.clusters.modulePrefix, t.clusters.modulePrefix);
  ASSERT_EQ(four.pixelLinks.size(), 2u);
  EXPECT_EQ(particlesOfAtLeast(t, 3).particles.size(), 4u);
  EXPECT_EQ(particlesOfAtLeast(t, 5).particles.size(), 1u);
  EXPECT_EQ(particlesOfAtLeast(t, 0).particles.size(), 4u);
}

TEST(TruthSelection, FakesOfLeftOutParticlesAreMatchedAgainstTheWholeTruth) {
  const Truth whole = twoClustersPerModule();
  const Truth listed = particlesOfAtLeast(whole, 4);
  const std::vector<std::vector<std::int32_t>> tracks = {
      {0, 2, 4, 6},    // particle 0: listed, found
      {8, 10, 12},     // particle 1, left out: a fake of unlisted clusters, a real particle
      {20, 22, 23},    // clusters of no particle at all: a fake of unlisted clusters, random
      {8, 10, 1},      // 2 of particle 1's and one of particle 3's: a fake against both lists
      {14, 15, 16, 18} // particle 2, left out (3 modules): real
  };
  Validator v;
  v.addEvent(listed, tracks, &whole);
  const ValidationResult& r = v.result();
  EXPECT_EQ(r.tracks, 5u);
  EXPECT_EQ(r.fakes, 4u);
  EXPECT_EQ(r.unlistedFakes, 3u);
  EXPECT_TRUE(r.wholeTruthCompared);
  EXPECT_EQ(r.particlesLeftOut, 2u);
  EXPECT_EQ(r.unlistedFakesReal, 2u);
  EXPECT_EQ(r.wholeTruthFakes, 2u);
  EXPECT_DOUBLE_EQ(r.wholeTruthFakeRate(), 2.0 / 5.0);
  // The efficiency is the listed particles': particle 3 is missed.
  EXPECT_EQ(r.all[int(Category::Velo)].reconstructible, 2u);
  EXPECT_EQ(r.all[int(Category::Velo)].reconstructed, 1u);
  const nlohmann::json j = toJson(r);
  EXPECT_EQ(j.at("fakes_of_unlisted_clusters_matching_a_particle"), 2);
  EXPECT_EQ(j.at("fakes_whole_truth"), 2);
  EXPECT_EQ(j.at("particles_left_out"), 2);
  EXPECT_NE(toText(r).find("2 of the 3 fakes of unlisted clusters match one, 1 none"), std::string::npos) << toText(r);
}

TEST(TruthSelection, WithoutTheWholeTruthNothingIsMatchedTwice) {
  const Truth whole = twoClustersPerModule();
  const std::vector<std::vector<std::int32_t>> tracks = {{8, 10, 12}, {20, 22, 23}};
  Validator v;
  v.addEvent(particlesOfAtLeast(whole, 4), tracks);
  EXPECT_FALSE(v.result().wholeTruthCompared);
  EXPECT_EQ(v.result().unlistedFakes, 2u);
  EXPECT_EQ(v.result().unlistedFakesReal, 0u);
  EXPECT_FALSE(toJson(v.result()).contains("fakes_whole_truth"));
  EXPECT_EQ(toText(v.result()).find("against the whole truth"), std::string::npos);
}
