#pragma once
// The super pixels of one event as masks by (sensor, SP column, SP row), and their packing into
// raw banks with the isolation flag worked out from the neighbours, as the VELO-PIX front end
// sets it. The digitiser fills one from pixels; the pile-up mixer ORs several events' into one.
#include <cstdint>
#include <map>

#include "events/RawBanks.h"

namespace velobench {

class SuperPixelMasks {
public:
  void addPixel(int sensor, int column, int row) {
    m_masks[key(sensor, column / 2, row / 4)] |= std::uint8_t(1u << ((column & 1) * 4 + (row & 3)));
  }
  void addSuperPixel(int sensor, std::uint32_t word);  // its mask ORed into what is there
  // Every SP word of well-formed banks (a count beyond its bank reads what is there).
  void addBanks(const RawBanks& banks);
  std::size_t size() const { return m_masks.size(); }
  // Banks in SP order per sensor; `isolated` (if given) receives how many SPs have no neighbour.
  RawBanks toBanks(std::size_t* isolated = nullptr) const;

private:
  static std::uint32_t key(int sensor, int spColumn, int spRow) {
    return (std::uint32_t(sensor) << 16) | (std::uint32_t(spColumn) << 6) | std::uint32_t(spRow);
  }
  std::map<std::uint32_t, std::uint8_t> m_masks;  // sorted by sensor, column, row
};

}  // namespace velobench
