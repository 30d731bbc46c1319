#include "events/SuperPixelMasks.h"

#include <algorithm>
#include <array>
#include <vector>

#include "events/SuperPixel.h"

namespace velobench {

void SuperPixelMasks::addSuperPixel(int sensor, std::uint32_t word, float timeNs) {
  add(key(sensor, spColumn(word), spRow(word)), spMask(word), timeNs);
}

void SuperPixelMasks::addBanks(const RawBanks& banks) {
  for (int s = 0; s < kNumSensors; ++s) {
    const auto bank = banks.bank(s);
    if (bank.empty()) continue;
    const auto times = banks.bankTimes(s);
    const std::size_t n = std::min<std::size_t>(bank[0], bank.size() - 1);
    for (std::size_t k = 1; k <= n; ++k) addSuperPixel(s, bank[k], times.empty() ? kNoTime : times[k]);
  }
}

RawBanks SuperPixelMasks::toBanks(std::size_t* isolatedCount) const {
  std::array<std::vector<std::uint32_t>, kNumSensors> words;
  std::array<std::vector<float>, kNumSensors> times;
  std::size_t isolatedSps = 0;
  for (const auto& [k, sp] : m_masks) {
    const std::uint8_t mask = sp.mask;
    const int s = int(k >> 16), spc = int((k >> 6) & 0x3FF), spr = int(k & 0x3F);
    bool isolated = true;
    for (int a = -1; a <= 1 && isolated; ++a)
      for (int b = -1; b <= 1; ++b) {
        if ((a == 0 && b == 0) || spc + a < 0 || spr + b < 0 || spc + a >= kSpColumns || spr + b >= kSpRows) continue;
        if (m_masks.count(key(s, spc + a, spr + b))) {
          isolated = false;
          break;
        }
      }
    words[s].push_back(encodeSuperPixel({mask, std::uint8_t(spr), std::uint16_t(spc), isolated}));
    times[s].push_back(sp.time);
    isolatedSps += isolated;
  }
  if (isolatedCount) *isolatedCount = isolatedSps;
  return makeRawBanks(words, hasTimes() ? &times : nullptr);
}

}  // namespace velobench
