// The loss breakdown of the validation (validation/LossBreakdown.h) on a hand-made truth.
#include <gtest/gtest.h>

#include "events/Geometry.h"
#include "validation/LossBreakdown.h"

using namespace velobench;

namespace {
// Clusters at z = 10 m mm of module m; each particle lists the modules it crosses.
Truth truthFromModules(const std::vector<std::vector<int>>& modulesOfParticle) {
  std::vector<std::pair<int, int>> byModule;  // (module, particle)
  for (int p = 0; p < int(modulesOfParticle.size()); ++p)
    for (int m : modulesOfParticle[p]) byModule.push_back({m, p});
  std::sort(byModule.begin(), byModule.end());
  Truth t;
  t.particles.resize(modulesOfParticle.size());
  for (auto& p : t.particles) {
    p.pid = 211;
    p.eta = 3.f;
    p.flags = kIsLong | kHasVelo;
  }
  auto& c = t.clusters;
  std::fill(c.modulePrefix.begin(), c.modulePrefix.end(), 0u);
  for (std::size_t i = 0; i < byModule.size(); ++i) {
    const auto [m, p] = byModule[i];
    c.x.push_back(float(p));
    c.y.push_back(0.f);
    c.z.push_back(10.f * m);
    t.particles[p].clusters.push_back(static_cast<std::uint32_t>(i));
    for (int k = m + 1; k <= kNumModules; ++k) ++c.modulePrefix[k];
  }
  return t;
}
std::vector<std::int32_t> clustersOf(const Truth& t, int particle, int from, int count) {
  auto cl = t.particles[particle].clusters;  // in module order, i.e. z order
  return std::vector<std::int32_t>(cl.begin() + from, cl.begin() + from + count);
}
}  // namespace

TEST(LossBreakdown, SortsEachLossIntoItsCause) {
  const Truth t = truthFromModules({
      {0, 2, 4, 6, 8, 10, 12, 14, 16, 18},  // 0: split in two tracks along z
      {0, 2, 4, 6, 8, 10, 12, 14, 16, 18},  // 1: found twice, the second track inside the first
      {0, 4, 8},                            // 2: no three consecutive planes: missed, no seed
      {0, 2, 4, 6, 8, 10},                  // 3: found without its last (highest z) cluster
  });
  const std::vector<std::vector<std::int32_t>> tracks = {
      clustersOf(t, 0, 0, 5), clustersOf(t, 0, 5, 5), clustersOf(t, 1, 0, 10), clustersOf(t, 1, 0, 6), clustersOf(t, 3, 0, 5),
      {clustersOf(t, 0, 0, 1)[0], clustersOf(t, 1, 1, 1)[0], clustersOf(t, 2, 2, 1)[0]},  // a fake of 3 hits
  };
  LossAnalyser a;
  a.addEvent(t, tracks);
  const LossBreakdown& b = a.result();
  EXPECT_EQ(b.clonesSplit, 1u);
  EXPECT_EQ(b.clonesSharingHits, 1u);
  EXPECT_EQ(b.clonesParallel, 0u);
  EXPECT_EQ(b.missed, 1u);
  EXPECT_EQ(b.missedNoSeed, 1u);
  EXPECT_EQ(b.lastHitLost, 2u);  // particle 3, and particle 0 whose best track is one half
  EXPECT_EQ(b.lastHitOther, 1u);
  EXPECT_EQ(b.lastHitTaken, 1u);
  EXPECT_EQ(b.fakesByHits[0], 1u);
}
