#include "events/DigitisationCheck.h"

#include <algorithm>
#include <cmath>

#include "events/ReferenceClustering.h"
#include "events/TruthMatching.h"

namespace velobench {

void DigitisationCheck::addEvent(const Event& ev, const VeloGeometry& geometry) {
  const auto& c = ev.truth.clusters;
  mcClusters += c.size();
  std::vector<std::uint32_t> pixelsOfMc(c.size(), 0);
  for (const auto& l : ev.truth.pixelLinks) ++pixelsOfMc[l.mcCluster];
  const auto reco = referenceClusters(ev.banks, geometry, {.keepPixels = true});
  for (const auto& rc : reco) {
    ++recoClusters;
    recoPixels += rc.pixelCount;
    std::int32_t owner = mcClusterOfChannel(ev.truth, rc.pixels.front());
    bool pure = owner >= 0;
    for (auto id : rc.pixels) pure = pure && mcClusterOfChannel(ev.truth, id) == owner;
    if (!pure || rc.pixelCount != pixelsOfMc[owner]) continue;
    const float dx = rc.x - c.x[owner], dy = rc.y - c.y[owner], dz = rc.z - c.z[owner];
    residualsUm.push_back(1000.f * std::sqrt(dx * dx + dy * dy + dz * dz));
    ++recovered;
  }
  // A cluster split into two reconstructed ones was counted as recovered by neither, since
  // neither holds all its pixels; nothing more to correct here.
}

double DigitisationCheck::residualRms() const {
  if (residualsUm.empty()) return 0.0;
  double s = 0;
  for (float r : residualsUm) s += double(r) * r;
  return std::sqrt(s / double(residualsUm.size()));
}

double DigitisationCheck::residualQuantile(double q) const {
  if (residualsUm.empty()) return 0.0;
  std::vector<float> v = residualsUm;
  const auto k = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * double(v.size()))));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

double DigitisationCheck::residualMax() const {
  return residualsUm.empty() ? 0.0 : *std::max_element(residualsUm.begin(), residualsUm.end());
}

}  // namespace velobench
