#pragma once
// Reference pixel-level clustering: decodes every SP to pixels and groups them into
// 8-connected components by a plain flood fill. Slow and obviously right: it is the yardstick
// for the digitiser's round trip and for the fast SP-level clustering in kernels/.
#include <cstdint>
#include <vector>

#include "events/Event.h"
#include "events/Geometry.h"

namespace velobench {

struct ReferenceCluster {
  int sensor;
  float x, y, z;               // global, mm
  std::uint32_t channel;       // smallest channel id of its pixels (the cluster's id)
  std::uint32_t pixelCount;
  std::vector<std::uint32_t> pixels;  // channel ids, filled only when asked for
};

struct ReferenceClusteringOptions {
  bool keepPixels = false;
};

// Pixels of one sensor's bank as channel ids, duplicates removed, sorted. Malformed SP words
// (reserved bits set, row or column out of range) and counts past the bank end are skipped.
std::vector<std::uint32_t> decodeSensorPixels(int sensor, std::span<const std::uint32_t> bank);

std::vector<ReferenceCluster> referenceClusters(const RawBanks& banks, const VeloGeometry& geometry,
                                                ReferenceClusteringOptions options = {});

}  // namespace velobench
