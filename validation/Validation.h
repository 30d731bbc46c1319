#pragma once
// Physics validation with the paper's definitions (sections 1.2 and 3.3):
//  - reconstructible: at least 3 VELO clusters;
//  - categories: velo (all reconstructible), long, from_b / from_d / strange (long particles
//    from beauty, charm, strange decays); each with 2 < eta < 5 and non-electrons
//    (`categories`) and without those cuts (`categories_all`);
//  - efficiency = reconstructed / reconstructible; clone rate = clones / (clones + reconstructed);
//    fake rate = fakes / all tracks (a fake matches no particle at all);
//  - hit efficiency of a reconstructed particle: its clusters on its best track / its clusters,
//    for all its clusters, its first three and its last (in the order it flies);
//  - efficiency of velo particles in bins of eta and of docaz (closest approach of the straight
//    line fitted to the particle's clusters to the z axis, mm), and where the clusters have
//    times, of the particle's time (particleTime);
//  - fakes made only of clusters of no listed particle are counted apart: a sample may list only
//    particles of several hits (the Upgrade 2 one lists those of at least 4 hits and modules), so
//    that the 3-hit track of a real particle it leaves out is a fake against its truth; given
//    the whole truth as well (a sample that lists every particle, restricted by
//    particlesOfAtLeast to look like it), those fakes are matched against it too, which tells the
//    real particles among them from random combinations.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "events/Event.h"
#include "validation/TruthMatching.h"

namespace velobench {

enum class Category { Velo = 0, Long, FromB, FromD, Strange };
inline constexpr int kNumCategories = 5;
inline constexpr std::array<const char*, kNumCategories> kCategoryKeys = {"velo", "long", "from_b", "from_d", "strange"};
inline constexpr std::array<const char*, kNumCategories> kCategoryTitles = {"Velo", "Long", "From B", "From D", "Strange"};

struct CategoryTally {
  std::uint64_t reconstructible = 0, reconstructed = 0, clones = 0;
  double hitEffSum = 0, first3Sum = 0, lastSum = 0;  // summed over reconstructed particles
  double efficiency() const { return reconstructible ? double(reconstructed) / double(reconstructible) : 0.0; }
  double cloneRate() const { return clones + reconstructed ? double(clones) / double(clones + reconstructed) : 0.0; }
  double hitEfficiency() const { return reconstructed ? hitEffSum / double(reconstructed) : 0.0; }
  double first3HitEfficiency() const { return reconstructed ? first3Sum / double(reconstructed) : 0.0; }
  double lastHitEfficiency() const { return reconstructed ? lastSum / double(reconstructed) : 0.0; }
};

struct BinnedEfficiency {
  std::vector<double> edges;
  std::vector<std::uint64_t> reconstructible, reconstructed;
  explicit BinnedEfficiency(std::vector<double> e)
      : edges(std::move(e)), reconstructible(edges.size() - 1, 0), reconstructed(edges.size() - 1, 0) {}
  void fill(double v, bool found);
};

struct ValidationResult {
  std::uint64_t events = 0, tracks = 0, fakes = 0;
  std::uint64_t unlistedFakes = 0;  // fakes all of whose clusters belong to no listed particle
  // With the whole truth given (Validator::addEvent): the particles it has that the validated
  // truth leaves out, the fakes against it and the unlisted fakes that match one of its particles.
  bool wholeTruthCompared = false;
  std::uint64_t particlesLeftOut = 0, wholeTruthFakes = 0, unlistedFakesReal = 0;
  bool hasTimes = false;            // the events' clusters have times (timeBins is filled)
  std::array<CategoryTally, kNumCategories> cut{}, all{};
  BinnedEfficiency etaBins{{-5.0, -4.0, -3.0, -2.5, -2.0, -1.5, -1.0, 0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0}};
  BinnedEfficiency docazBins{{0.0, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0}};
  // ns; the Upgrade 2 particles spread over about +-0.4 ns (5% to 95%).
  BinnedEfficiency timeBins{{-1.0, -0.5, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.5, 1.0}};
  double fakeRate() const { return tracks ? double(fakes) / double(tracks) : 0.0; }
  // The fake rate without the tracks made only of unlisted clusters.
  double listedFakeRate() const {
    return tracks > unlistedFakes ? double(fakes - unlistedFakes) / double(tracks - unlistedFakes) : 0.0;
  }
  double wholeTruthFakeRate() const { return tracks ? double(wholeTruthFakes) / double(tracks) : 0.0; }
};

// Straight-line fit to the particle's clusters: distance of closest approach to the z axis, mm.
double docaz(const McParticle& p, const ClusterList& clusters);
// The particle's time at the beam line, ns: the median over its clusters of their time less the
// flight time from the closest approach of that line to the z axis, in its direction of flight
// judged at the clusters' mean z (events/FlightTime.h, lineFrame). NaN when the clusters have no
// times.
double particleTime(const McParticle& p, const ClusterList& clusters);

bool isReconstructible(const McParticle& p);
// Whether the particle is in the category, with or without the 2 < eta < 5, non-electron cut.
bool inCategory(const McParticle& p, Category c, bool withCuts);

class Validator {
public:
  // Tracks of one event, each as the MC cluster index of every hit (kNoMcCluster for none).
  // `wholeTruth`, where `truth` lists only some of its particles (particlesOfAtLeast), is the
  // list they were taken from: its clusters are `truth`'s.
  void addEvent(const Truth& truth, std::span<const std::vector<std::int32_t>> tracks, const Truth* wholeTruth = nullptr);
  const ValidationResult& result() const { return m_result; }

private:
  ValidationResult m_result;
  std::vector<std::uint32_t> m_scratch;
  std::vector<ParticleMatch> m_matches, m_wholeMatches;
};

nlohmann::json toJson(const ValidationResult& r);
// Laid out like the paper's tables 2 (efficiency, fakes), 3 (clones) and 4 (hit efficiencies).
std::string toText(const ValidationResult& r);
// A rate of category `t` in %, right-aligned in `width` characters, or a dash where the category
// has no reconstructible particle (the Upgrade 2 sample lists no B or D decays): its 0.00 would
// read as measured.
std::string percentCell(const CategoryTally& t, double rate, int width);

}  // namespace velobench
