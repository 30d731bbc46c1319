// The .vpev reader on arbitrary bytes: header, sensor offsets, index, then every event decoded.
// Seeds: small files written by the importer (with and without truth, versions 1 to 3).
#include <cstddef>
#include <cstdint>

#include "events/Error.h"
#include "events/EventFile.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace velobench;
  const std::string path = fuzz::writeScratchFile(".vpev", data, size);
  try {
    EventFileReader reader(path);
    for (std::size_t i = 0; i < reader.eventCount(); ++i) {
      const Event ev = reader.read(i);
      if (ev.hasTruth && ev.truth.clusters.x.size() != ev.truth.clusters.modulePrefix.back()) __builtin_trap();
    }
  } catch (const InputError&) {
  }
  return 0;
}
