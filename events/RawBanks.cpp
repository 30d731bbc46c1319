#include "events/RawBanks.h"

#include <algorithm>
#include <limits>

namespace velobench {

std::size_t RawBanks::superPixelCount() const {
  std::size_t n = 0;
  for (int s = 0; s < kNumSensors; ++s) {
    const auto b = bank(s);
    if (!b.empty()) n += std::min<std::size_t>(b[0], b.size() - 1);
  }
  return n;
}

RawBanks makeRawBanks(const std::array<std::vector<std::uint32_t>, kNumSensors>& spWords,
                      const std::array<std::vector<float>, kNumSensors>* spTimes) {
  RawBanks banks;
  banks.version.fill(kVpBankVersion);
  std::size_t total = 0;
  for (const auto& v : spWords) total += v.size() + 1;
  banks.words.reserve(total);
  if (spTimes) banks.spTime.reserve(total);
  for (int s = 0; s < kNumSensors; ++s) {
    banks.offset[s] = static_cast<std::uint32_t>(banks.words.size());
    banks.words.push_back(static_cast<std::uint32_t>(spWords[s].size()));
    banks.words.insert(banks.words.end(), spWords[s].begin(), spWords[s].end());
    if (spTimes) {
      banks.spTime.push_back(std::numeric_limits<float>::quiet_NaN());
      banks.spTime.insert(banks.spTime.end(), (*spTimes)[s].begin(), (*spTimes)[s].end());
      banks.spTime.resize(banks.words.size(), std::numeric_limits<float>::quiet_NaN());
    }
  }
  banks.offset[kNumSensors] = static_cast<std::uint32_t>(banks.words.size());
  return banks;
}

}  // namespace velobench
