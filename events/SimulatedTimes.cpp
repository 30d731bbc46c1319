#include "events/SimulatedTimes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "events/FlightTime.h"
#include "events/TimeResolution.h"

namespace velobench {

namespace {

// The keys of the generator's draws: a group's time and a lone cluster's, apart.
constexpr std::uint64_t kGroupKey = std::uint64_t(1) << 40;
constexpr std::uint64_t kClusterKey = std::uint64_t(2) << 40;

// A particle's line through its first and last cluster in z; valid where they lie 1 mm apart.
struct ParticleLine {
  bool valid = false;
  TrackTime frame;  // beam point and signed flight per mm
  float doca = 0;   // mm from the beam axis at the beam point
  float slope = 0;  // sqrt(tx^2 + ty^2)
};

ParticleLine lineOf(const McParticle& p, const ClusterList& c) {
  ParticleLine l;
  if (p.clusters.size() < 2) return l;
  const auto [lo, hi] = std::minmax_element(p.clusters.begin(), p.clusters.end(), [&](auto a, auto b) { return c.z[a] < c.z[b]; });
  const float dz = c.z[*hi] - c.z[*lo];
  if (!(dz >= 1.f)) return l;
  const float tx = (c.x[*hi] - c.x[*lo]) / dz, ty = (c.y[*hi] - c.y[*lo]) / dz;
  l.frame = lineFrame(c.x[*lo], c.y[*lo], c.z[*lo], tx, ty);
  // A sample with kinematics says which way the particle flew: the sign of its eta.
  if (p.has(kKinematicsKnown)) l.frame.flightPerZ = (p.eta >= 0.f ? 1.f : -1.f) * flightPerZ(tx, ty);
  const float dzb = l.frame.zBeam - c.z[*lo];
  l.doca = std::hypot(c.x[*lo] + tx * dzb, c.y[*lo] + ty * dzb);
  l.slope = std::hypot(tx, ty);
  l.valid = true;
  return l;
}

// Each particle's time group under the model.
std::vector<int> groupsOf(const std::vector<ParticleLine>& lines, SimulatedTimesModel model, int* groups) {
  const int n = static_cast<int>(lines.size());
  std::vector<int> group(n, 0);
  if (model == SimulatedTimesModel::Crossing) {
    *groups = 1;
    return group;
  }
  if (model == SimulatedTimesModel::Particle) {
    std::iota(group.begin(), group.end(), 0);
    *groups = n;
    return group;
  }
  std::vector<int> prompt;
  for (int i = 0; i < n; ++i)
    if (lines[i].valid && lines[i].doca < kPromptDoca && lines[i].slope >= kSeedSlope && std::abs(lines[i].frame.zBeam) < kLuminousHalfLength)
      prompt.push_back(i);
  std::sort(prompt.begin(), prompt.end(), [&](int a, int b) { return lines[a].frame.zBeam < lines[b].frame.zBeam; });
  int next = 0;
  std::vector<float> groupZ;  // the mean beam point of each collision
  std::vector<int> members;
  for (std::size_t k = 0; k < prompt.size(); ++k) {
    const float z = lines[prompt[k]].frame.zBeam;
    if (k == 0 || z - lines[prompt[k - 1]].frame.zBeam > kCollisionGap) {
      groupZ.push_back(0.f);
      members.push_back(0);
      ++next;
    }
    group[prompt[k]] = next - 1;
    groupZ.back() += z;
    ++members.back();
  }
  for (std::size_t g = 0; g < groupZ.size(); ++g) groupZ[g] /= float(members[g]);
  std::vector<bool> isPrompt(n, false);
  for (int i : prompt) isPrompt[i] = true;
  for (int i = 0; i < n; ++i) {
    if (isPrompt[i]) continue;
    int best = -1;
    if (lines[i].valid)
      for (std::size_t g = 0; g < groupZ.size(); ++g)
        if (std::abs(groupZ[g] - lines[i].frame.zBeam) < kJoinDistance &&
            (best < 0 || std::abs(groupZ[g] - lines[i].frame.zBeam) < std::abs(groupZ[best] - lines[i].frame.zBeam)))
          best = static_cast<int>(g);
    group[i] = best >= 0 ? best : next++;
  }
  *groups = static_cast<int>(groupZ.size());
  return group;
}

}  // namespace

const char* simulatedTimesModelName(SimulatedTimesModel m) {
  switch (m) {
    case SimulatedTimesModel::Particle: return "particle";
    case SimulatedTimesModel::Collision: return "collision";
    case SimulatedTimesModel::Crossing: return "crossing";
  }
  return "?";
}

bool parseSimulatedTimesModel(const std::string& name, SimulatedTimesModel* out) {
  for (auto m : {SimulatedTimesModel::Particle, SimulatedTimesModel::Collision, SimulatedTimesModel::Crossing})
    if (name == simulatedTimesModelName(m)) {
      *out = m;
      return true;
    }
  return false;
}

int simulateHitTimes(Event& event, const SimulatedTimes& times, const Digitiser& digitiser) {
  ClusterList& c = event.truth.clusters;
  const auto& particles = event.truth.particles;
  std::vector<ParticleLine> lines;
  lines.reserve(particles.size());
  for (const auto& p : particles) lines.push_back(lineOf(p, c));
  int groups = 0;
  const std::vector<int> group = groupsOf(lines, times.model, &groups);
  const auto draw = [&](std::uint64_t key) { return static_cast<float>(times.sigma * timeErrorOf(times.seed, event.number, key)); };

  c.t.assign(c.size(), 0.f);
  std::vector<bool> set(c.size(), false);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const float t0 = draw(kGroupKey + static_cast<std::uint64_t>(group[i]));
    for (auto k : particles[i].clusters) {
      if (k >= c.size() || set[k]) continue;  // a cluster two particles made keeps the first's time
      const TrackTime frame = lines[i].valid ? lines[i].frame : originFrame(c.z[k]);
      c.t[k] = t0 + (c.z[k] - frame.zBeam) * frame.flightPerZ;
      set[k] = true;
    }
  }
  for (std::size_t k = 0; k < c.size(); ++k)
    if (!set[k]) c.t[k] = draw(kClusterKey + k) + originFrame(c.z[k]).flightPerZ * c.z[k];
  digitiser.digitise(event);
  return groups;
}

}  // namespace velobench
