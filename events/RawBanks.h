#pragma once
// The VELO-PIX raw banks of one event: one bank per sensor, each a uint32 count followed by
// that many SP words (the payload of an LHCb VP bank, type 63 version 2). Kept as one flat
// word array with an offset per sensor, so that a bank is a span and nothing is allocated
// when reading it.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "events/Geometry.h"

namespace velobench {

inline constexpr std::uint8_t kVpBankType = 63;
inline constexpr std::uint8_t kVpBankVersion = 2;

struct RawBanks {
  std::array<std::uint32_t, kNumSensors + 1> offset{};  // bank s = words[offset[s], offset[s+1])
  std::array<std::uint8_t, kNumSensors> version{};      // bank version as read (2 expected)
  std::vector<std::uint32_t> words;
  // The time of each SP word in ns (the earliest of its pixels), as a timing front end would give
  // it; the count words hold NaN. Empty when the banks carry no times: LHCb's VP banks have no
  // room for them, so only digitised events with MC times (the Upgrade 2 sample) have them.
  std::vector<float> spTime;
  bool hasTimes() const { return !spTime.empty(); }
  std::span<const float> bankTimes(int sensor) const {
    if (spTime.empty()) return {};
    return {spTime.data() + offset[sensor], spTime.data() + offset[sensor + 1]};
  }

  std::span<const std::uint32_t> bank(int sensor) const {
    return {words.data() + offset[sensor], words.data() + offset[sensor + 1]};
  }
  std::size_t bankCount() const {
    std::size_t n = 0;
    for (int s = 0; s < kNumSensors; ++s) n += offset[s + 1] > offset[s];
    return n;
  }
  // SP words declared by the bank counts (what a decoder would read), bounded by the bank size.
  std::size_t superPixelCount() const;

  void clear() {
    offset.fill(0);
    version.fill(kVpBankVersion);
    words.clear();
    spTime.clear();
  }
};

// Builds RawBanks from per-sensor SP word lists (count words are added here), with the SP times
// when `spTimesPerSensor` is given (one per word).
RawBanks makeRawBanks(const std::array<std::vector<std::uint32_t>, kNumSensors>& spWordsPerSensor,
                      const std::array<std::vector<float>, kNumSensors>* spTimesPerSensor = nullptr);

}  // namespace velobench
