#pragma once
// Event data: raw banks plus optional Monte-Carlo truth. Plain data, no algorithms.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "events/RawBanks.h"

namespace velobench {

// Clusters as SoA, ordered by module: module m holds [modulePrefix[m], modulePrefix[m+1]).
// Positions in mm, LHCb global frame; t in ns where the sample has it (Upgrade 2).
struct ClusterList {
  std::vector<std::uint32_t> modulePrefix = std::vector<std::uint32_t>(kNumModules + 1, 0);
  std::vector<float> x, y, z, t;
  std::size_t size() const { return x.size(); }
  int moduleOf(std::size_t cluster) const {
    return static_cast<int>(std::upper_bound(modulePrefix.begin(), modulePrefix.end(), cluster) - modulePrefix.begin()) - 1;
  }
};

enum ParticleFlag : std::uint32_t {
  kIsLong = 1u << 0,
  kIsDown = 1u << 1,
  kHasVelo = 1u << 2,
  kHasUT = 1u << 3,
  kHasScifi = 1u << 4,
  kFromBeauty = 1u << 5,
  kFromCharm = 1u << 6,
  kFromStrange = 1u << 7,
  kKinematicsKnown = 1u << 8,  // pid, p, pt, eta, phi, charge come from the sample (not Upgrade 2)
};

struct McParticle {
  std::int64_t key = 0;
  std::int32_t pid = 0;    // PDG code
  float p = 0, pt = 0;     // MeV
  float eta = 0, phi = 0;
  float charge = 0;
  std::uint32_t flags = 0;
  std::vector<std::uint32_t> clusters;  // indices into Truth::clusters
  bool has(ParticleFlag f) const { return (flags & f) != 0; }
};

// Truth link of one digitised pixel (an LHCb channel id) to the MC cluster that made it.
struct PixelLink {
  std::uint32_t channel;
  std::uint32_t mcCluster;
};

struct Truth {
  ClusterList clusters;
  std::vector<McParticle> particles;
  std::vector<PixelLink> pixelLinks;  // sorted by channel; empty when the event was not digitised
};

struct Event {
  std::uint64_t number = 0;  // position in the input it came from
  RawBanks banks;
  bool hasTruth = false;
  Truth truth;
};

}  // namespace velobench
