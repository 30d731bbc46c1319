#pragma once
// The super pixels of one event as masks by (sensor, SP column, SP row), and their packing into
// raw banks with the isolation flag worked out from the neighbours, as the VELO-PIX front end
// sets it. The digitiser fills one from pixels; the pile-up mixer ORs several events' into one.
#include <cstdint>
#include <algorithm>
#include <limits>
#include <map>

#include "events/RawBanks.h"

namespace velobench {

// An SP's time is the earliest of its pixels' (ns), as a front end that time-stamps the first
// hit of an SP would give; the banks carry times only when every pixel came with one.
class SuperPixelMasks {
public:
  void addPixel(int sensor, int column, int row) { add(key(sensor, column / 2, row / 4), pixelBit(column, row), kNoTime); }
  void addPixel(int sensor, int column, int row, float timeNs) {
    add(key(sensor, column / 2, row / 4), pixelBit(column, row), timeNs);
  }
  void addSuperPixel(int sensor, std::uint32_t word, float timeNs = kNoTime);  // its mask ORed into what is there
  // Every SP word of well-formed banks (a count beyond its bank reads what is there), with its time.
  void addBanks(const RawBanks& banks);
  std::size_t size() const { return m_masks.size(); }
  bool hasTimes() const { return m_timed && !m_untimed; }
  // Banks in SP order per sensor, with SP times when hasTimes(); `isolated` (if given) receives
  // how many SPs have no neighbour.
  RawBanks toBanks(std::size_t* isolated = nullptr) const;

private:
  static constexpr float kNoTime = std::numeric_limits<float>::quiet_NaN();
  struct Sp {
    std::uint8_t mask = 0;
    float time = std::numeric_limits<float>::infinity();
  };
  static std::uint32_t key(int sensor, int spColumn, int spRow) {
    return (std::uint32_t(sensor) << 16) | (std::uint32_t(spColumn) << 6) | std::uint32_t(spRow);
  }
  static std::uint8_t pixelBit(int column, int row) { return std::uint8_t(1u << ((column & 1) * 4 + (row & 3))); }
  void add(std::uint32_t k, std::uint8_t mask, float timeNs) {
    Sp& sp = m_masks[k];
    sp.mask |= mask;
    if (timeNs == timeNs) {
      m_timed = true;
      sp.time = std::min(sp.time, timeNs);
    } else {
      m_untimed = true;
    }
  }
  std::map<std::uint32_t, Sp> m_masks;  // sorted by sensor, column, row
  bool m_timed = false, m_untimed = false;
};

}  // namespace velobench
