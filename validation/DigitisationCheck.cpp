#include "validation/DigitisationCheck.h"

#include <algorithm>
#include <cmath>

namespace velobench {

DigitisationCheck::GridOffset DigitisationCheck::inputGridOffset() const {
  const SensorOffsetMap map = fitInputGridOffset();
  GridOffset out;
  out.residualsUm.reserve(samples.size());
  for (const auto& s : samples) {
    const auto o = map.offsetUm(s.sensor, s.u, s.v);
    double left = 0;
    for (int k = 0; k < 3; ++k) left += (s.d[k] - o[k]) * (s.d[k] - o[k]);
    out.residualsUm.push_back(static_cast<float>(std::sqrt(left)));
  }
  out.maxSensorOffsetUm = largestOffsetUm(map);
  return out;
}

double DigitisationCheck::largestOffsetUm(const SensorOffsetMap& map) const {
  double largest = 0;
  for (const auto& s : samples) {
    const auto o = map.offsetUm(s.sensor, s.u, s.v);
    largest = std::max(largest, std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]));
  }
  return largest;
}

ResidualSummary summarise(const std::vector<float>& residualsUm) {
  ResidualSummary out;
  if (residualsUm.empty()) return out;
  double sum = 0;
  for (float r : residualsUm) sum += double(r) * r;
  out.rms = std::sqrt(sum / double(residualsUm.size()));
  std::vector<float> v = residualsUm;
  const auto k = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(0.99 * double(v.size()))));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  out.p99 = v[k];
  out.max = *std::max_element(v.begin(), v.end());
  return out;
}

}  // namespace velobench
