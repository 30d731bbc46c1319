// events/SimulatedTimes.h on the bundled Bs->phi phi events: the super pixels stay the stored
// ones and gain times; a particle's clusters agree in beam time; the models share times as they
// say (every particle its own, a collision's one, the crossing's one); the spread is sigma; the
// times are reproducible from the seed.
#include "events/SimulatedTimes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "events/EventFile.h"
#include "events/FlightTime.h"
#include "events/Geometry.h"
#include "events/SensorOffsetMap.h"
#include "tests/TestData.h"

using namespace velobench;
using velobench::test::dataPath;

namespace {

struct Loaded {
  std::vector<Event> events;
  VeloGeometry geometry;
};

const Loaded& bundled() {
  static const Loaded l = [] {
    SensorOffsetMap offsets;
    auto events = loadEvents(dataPath("bsphiphi.vpev"), dataPath("velo_geometry.bin"), 10, &offsets);
    return Loaded{std::move(events), VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets)};
  }();
  return l;
}

std::vector<Event> timed(SimulatedTimesModel model, std::uint64_t seed = 1, std::vector<int>* groups = nullptr) {
  std::vector<Event> events = bundled().events;
  const Digitiser digitiser(bundled().geometry);
  for (auto& ev : events) {
    const int g = simulateHitTimes(ev, {model, 0.22f, seed}, digitiser);
    if (groups) groups->push_back(g);
  }
  return events;
}

// The beam time of each cluster of a particle with a line (first and last cluster 1 mm or more
// apart), along that line, flying the way its eta points: what the simulation promises.
std::vector<double> beamTimes(const Event& ev, const McParticle& p) {
  const auto& c = ev.truth.clusters;
  const auto [lo, hi] = std::minmax_element(p.clusters.begin(), p.clusters.end(), [&](auto a, auto b) { return c.z[a] < c.z[b]; });
  const float dz = c.z[*hi] - c.z[*lo];
  if (p.clusters.size() < 2 || dz < 1.f) return {};
  const float tx = (c.x[*hi] - c.x[*lo]) / dz, ty = (c.y[*hi] - c.y[*lo]) / dz;
  const float zb = beamZ(c.x[*lo], c.y[*lo], c.z[*lo], tx, ty);
  const TrackTime frame{zb, (p.eta >= 0 ? 1.f : -1.f) * flightPerZ(tx, ty), 0.f};
  std::vector<double> out;
  for (auto k : p.clusters) out.push_back(frame.beamTime(c.z[k], c.t[k]));
  return out;
}

// Each particle's beam time (its first cluster's), for the particles of 3 clusters or more whose
// clusters no other particle shares.
std::vector<double> particleTimes(const Event& ev) {
  std::vector<int> owners(ev.truth.clusters.size(), 0);
  for (const auto& p : ev.truth.particles)
    for (auto k : p.clusters) ++owners[k];
  std::vector<double> out;
  for (const auto& p : ev.truth.particles) {
    if (p.clusters.size() < 3 || std::any_of(p.clusters.begin(), p.clusters.end(), [&](auto k) { return owners[k] > 1; })) continue;
    const auto t = beamTimes(ev, p);
    if (!t.empty()) out.push_back(t[0]);
  }
  return out;
}

}  // namespace

TEST(SimulatedTimes, TheSuperPixelsStayTheStoredOnesAndGainTimes) {
  const auto events = timed(SimulatedTimesModel::Collision);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_FALSE(bundled().events[i].banks.hasTimes());
    EXPECT_EQ(events[i].banks.words, bundled().events[i].banks.words) << "event " << i;
    ASSERT_TRUE(events[i].banks.hasTimes());
    EXPECT_TRUE(std::any_of(events[i].banks.spTime.begin(), events[i].banks.spTime.end(), [](float t) { return std::isfinite(t) && t != 0.f; }));
  }
}

TEST(SimulatedTimes, AParticlesClustersAgreeInBeamTime) {
  const auto events = timed(SimulatedTimesModel::Particle);
  std::vector<int> owners;
  int particles = 0;
  for (const auto& ev : events) {
    owners.assign(ev.truth.clusters.size(), 0);
    for (const auto& p : ev.truth.particles)
      for (auto k : p.clusters) ++owners[k];
    for (const auto& p : ev.truth.particles) {
      if (std::any_of(p.clusters.begin(), p.clusters.end(), [&](auto k) { return owners[k] > 1; })) continue;
      const auto t = beamTimes(ev, p);
      if (t.empty()) continue;
      ++particles;
      EXPECT_LT(*std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end()), 1e-3);  // 1 ps
    }
  }
  EXPECT_GT(particles, 1000);
}

TEST(SimulatedTimes, TheModelsShareTimesAsTheySay) {
  // Times apart by more than 0.01 ps (the beam times' float error is about 1e-4 ps; two of 200
  // particles' own times come that close about once in 300 pairs of neighbours).
  const auto distinct = [](std::vector<double> t) {
    std::sort(t.begin(), t.end());
    std::size_t n = t.empty() ? 0 : 1;
    for (std::size_t i = 1; i < t.size(); ++i) n += t[i] - t[i - 1] > 1e-5;
    return n;
  };
  std::vector<int> collisions;
  const auto byParticle = timed(SimulatedTimesModel::Particle), byCrossing = timed(SimulatedTimesModel::Crossing),
             byCollision = timed(SimulatedTimesModel::Collision, 1, &collisions);
  double meanCollisions = 0;
  for (std::size_t i = 0; i < byParticle.size(); ++i) {
    const auto p = particleTimes(byParticle[i]), x = particleTimes(byCrossing[i]), c = particleTimes(byCollision[i]);
    ASSERT_GT(p.size(), 50u);
    EXPECT_GT(distinct(p), p.size() * 95 / 100) << "event " << i;  // every particle its own time
    EXPECT_EQ(distinct(x), 1u) << "event " << i;           // the crossing's one
    // A collision's particles one time: more than one collision, fewer times than particles
    // (the decay products joined to theirs, the far ones alone).
    EXPECT_GT(distinct(c), 1u) << "event " << i;
    EXPECT_LT(distinct(c), p.size() / 3) << "event " << i;
    meanCollisions += collisions[i] / double(byParticle.size());
  }
  // The Upgrade 1 conditions: about 7.6 collisions per crossing (nu = 7.6), the signal's among
  // them; a collision of few tracks in the acceptance is missed or merged at times.
  EXPECT_GT(meanCollisions, 4.0);
  EXPECT_LT(meanCollisions, 11.0);
}

TEST(SimulatedTimes, TheSpreadIsSigmaAndTheSeedReproducesIt) {
  const auto a = timed(SimulatedTimesModel::Particle, 5), b = timed(SimulatedTimesModel::Particle, 5), c = timed(SimulatedTimesModel::Particle, 6);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].truth.clusters.t, b[i].truth.clusters.t);
    EXPECT_NE(a[i].truth.clusters.t, c[i].truth.clusters.t);
    for (double t : particleTimes(a[i])) sum += t, sum2 += t * t, ++n;
  }
  ASSERT_GT(n, 1000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  // n of about 2,000: the standard errors of the mean and the sd are 0.005 and 0.0035 ns.
  EXPECT_NEAR(mean, 0.0, 0.025);
  EXPECT_NEAR(sd, 0.22, 0.02);
}
