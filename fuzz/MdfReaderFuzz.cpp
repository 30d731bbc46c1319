// The MDF reader on arbitrary bytes: every event indexed, its banks summarised and its VELO
// banks gathered. Seeds: events of data/minbias.mdf (with their Hash32 checksums and with the
// checksum word zeroed, so mutations reach the banks).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "events/Error.h"
#include "events/MdfReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace velobench;
  try {
    const MdfReader mdf("fuzz.mdf", std::vector<std::uint8_t>(data, data + size));
    std::size_t words = 0;
    for (std::size_t i = 0; i < mdf.eventCount(); ++i) {
      const Event ev = mdf.vpEvent(i);
      words += ev.banks.words.size() + ev.banks.superPixelCount();
    }
    if (words == static_cast<std::size_t>(-1)) __builtin_trap();  // keeps the reads observable
  } catch (const InputError&) {
  }
  return 0;
}
