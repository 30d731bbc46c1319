#pragma once
// Round trip of the digitiser: cluster the digitised banks with the reference clustering and
// compare with the MC clusters they came from. An MC cluster is recovered when exactly one
// reconstructed cluster is made of its pixels and of no others.
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"

namespace velobench {

struct DigitisationCheck {
  std::uint64_t mcClusters = 0;
  std::uint64_t recovered = 0;
  std::uint64_t recoClusters = 0;
  std::uint64_t recoPixels = 0;
  std::vector<float> residualsUm;  // 3D distance, recovered clusters

  void addEvent(const Event& ev, const VeloGeometry& geometry);
  double recoveredFraction() const { return mcClusters ? double(recovered) / double(mcClusters) : 0.0; }
  double pixelsPerCluster() const { return recoClusters ? double(recoPixels) / double(recoClusters) : 0.0; }
  double residualRms() const;
  double residualQuantile(double q) const;  // sorts a copy
  double residualMax() const;
};

}  // namespace velobench
