#include "events/DigitisationRoundTrip.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "events/ReferenceClustering.h"
#include "events/TruthLinks.h"

namespace velobench {

void DigitisationRoundTrip::addEvent(const Event& ev, const VeloGeometry& geometry) {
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
    const float dx = c.x[owner] - rc.x, dy = c.y[owner] - rc.y, dz = c.z[owner] - rc.z;
    residualsUm.push_back(1000.f * std::sqrt(dx * dx + dy * dy + dz * dz));
    const auto& q = geometry.sensor(rc.sensor).inverse;  // global to local axes
    const float du = q[0] * dx + q[1] * dy + q[2] * dz, dv = q[3] * dx + q[4] * dy + q[5] * dz;
    inPlaneResidualsUm.push_back(1000.f * std::sqrt(du * du + dv * dv));
    const Point3 local = geometry.globalToLocal(rc.sensor, {rc.x, rc.y, rc.z});
    samples.push_back({rc.sensor, local.x, local.y, {1000.f * dx, 1000.f * dy, 1000.f * dz}});
    ++recovered;
  }
  // A cluster split into two reconstructed ones was counted as recovered by neither, since
  // neither holds all its pixels; nothing more to correct here.
}

namespace {

// Solves m * x = r for the three right-hand sides in the columns of r (Gaussian elimination with
// partial pivoting); false when m is singular (a sensor with too few clusters to fit).
bool solve3(std::array<std::array<double, 3>, 3> m, std::array<std::array<double, 3>, 3>& r) {
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 3; ++row)
      if (std::abs(m[row][col]) > std::abs(m[pivot][col])) pivot = row;
    if (std::abs(m[pivot][col]) < 1e-9) return false;
    std::swap(m[col], m[pivot]);
    std::swap(r[col], r[pivot]);
    for (int row = 0; row < 3; ++row) {
      if (row == col) continue;
      const double f = m[row][col] / m[col][col];
      for (int k = 0; k < 3; ++k) {
        m[row][k] -= f * m[col][k];
        r[row][k] -= f * r[col][k];
      }
    }
  }
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 3; ++k) r[row][k] /= m[row][row];
  return true;
}

}  // namespace

// Fewer clusters than this on a sensor leave its map at zero: a fit of nine numbers to a few
// residuals of 1 um rounding would follow the rounding.
constexpr std::size_t kMinSamplesPerSensor = 200;

SensorOffsetMap DigitisationRoundTrip::fitInputGridOffset(double maxResidualUm) const {
  using M3 = std::array<std::array<double, 3>, 3>;
  std::vector<M3> normal(kNumSensors, M3{}), rhs(kNumSensors, M3{});
  std::vector<std::size_t> count(kNumSensors, 0);
  for (std::size_t n = 0; n < samples.size(); ++n) {
    if (residualsUm[n] > maxResidualUm) continue;
    const auto& s = samples[n];
    const double b[3] = {1.0, s.u, s.v};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) {
        normal[s.sensor][i][k] += b[i] * b[k];
        rhs[s.sensor][i][k] += b[i] * s.d[k];
      }
    ++count[s.sensor];
  }
  SensorOffsetMap map;
  for (int s = 0; s < kNumSensors; ++s)
    if (count[s] >= kMinSamplesPerSensor && solve3(normal[s], rhs[s])) map.terms[s] = rhs[s];
  return map;
}

}  // namespace velobench
