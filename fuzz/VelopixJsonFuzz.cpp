// The velopix JSON importer on arbitrary text, then the digitiser on the bundled geometry:
// every event that imports is turned into raw banks and pixel links.
// Seeds: trimmed events of the minimum-bias and Upgrade 2 samples.
#include <cstddef>
#include <cstdint>
#include <string>

#include "events/Digitiser.h"
#include "events/Error.h"
#include "events/Geometry.h"
#include "events/VelopixJson.h"
#include "fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace velobench;
  static const VeloGeometry geometry = VeloGeometry::load(fuzz::dataPath("velo_geometry.bin"));
  static const Digitiser digitiser(geometry);
  try {
    Event ev = parseVelopixJson(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    digitiser.digitise(ev);
    for (const auto& link : ev.truth.pixelLinks)
      if (link.mcCluster >= ev.truth.clusters.size()) __builtin_trap();
  } catch (const InputError&) {
  }
  return 0;
}
