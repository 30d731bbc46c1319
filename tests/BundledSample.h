#pragma once
// Bundled events with the geometry they are reconstructed in (with the sensor offsets their file
// carries), alone or each overlaid with the next k - 1 (events/PileupMix.h): the real input of
// the tests that compare two ways of one search.
#include <cstddef>
#include <string>
#include <vector>

#include "events/EventFile.h"
#include "events/Geometry.h"
#include "events/PileupMix.h"
#include "kernels/simd/Backend.h"
#include "reco/Pipeline.h"
#include "tests/TestData.h"

namespace velobench::test {

struct BundledSample {
  std::vector<Event> events;
  VeloGeometry geometry;
};

inline BundledSample bundledSample(const std::string& file, std::size_t events, int pileupMix = 1) {
  SensorOffsetMap offsets;
  auto loaded = loadEvents(dataPath(file), dataPath("velo_geometry.bin"), events, &offsets);
  if (pileupMix > 1) loaded = mixPileup(loaded, pileupMix);
  return {std::move(loaded), VeloGeometry::load(dataPath("velo_geometry.bin")).withSensorOffsets(offsets)};
}

// The bundled Bs->phi phi events overlaid 4 at a time (about 270 hits per plane), each
// reconstructed on `backend` with the parameters `configure` sets (a step switched off), then
// given to compare(reco): where a test runs that step two ways from the same tracks.
template <typename Configure, typename Compare>
void onOverlaidEvents(Backend backend, Configure configure, Compare compare) {
  static const BundledSample sample = bundledSample("bsphiphi.vpev", 24, 4);
  PipelineConfig config;
  config.backend = backend;
  configure(config.params);
  Reconstruction reco(sample.geometry, config);
  for (const auto& ev : sample.events) {
    reco.run(ev);
    compare(reco);
  }
}

}  // namespace velobench::test
