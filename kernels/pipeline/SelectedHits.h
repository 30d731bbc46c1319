#pragma once
// A subset of an event's hits, compacted by plane in hit order, for the closest-hit searches after
// the tracking (end extension, overlap seeds): they scan the hits they may take, not whole planes.
// Included only by translation units built without backend flags (see Containers.h).
#include <array>
#include <cstdint>
#include <vector>

#include "kernels/pipeline/EventHits.h"

namespace velobench {

struct SelectedHits {
  std::vector<float> x, y, z;
  std::vector<std::int32_t> hit;        // index into EventHits
  std::vector<std::int32_t> available;  // 1 until taken (BackendImpl::closestHit's flags)
  std::array<std::int32_t, kNumPlanes + 1> planeStart{};

  // Keeps the hits h with keep(h), every one available.
  template <typename Keep>
  void select(const EventHits& hits, Keep keep) {
    for (auto* v : {&x, &y, &z}) v->resize(hits.size());
    hit.resize(hits.size());
    std::int32_t n = 0;
    for (int plane = 0; plane < kNumPlanes; ++plane) {
      planeStart[plane] = n;
      for (auto h = hits.planePrefix[plane]; h < hits.planePrefix[plane + 1]; ++h) {
        x[n] = hits.x[h];
        y[n] = hits.y[h];
        z[n] = hits.z[h];
        hit[n] = static_cast<std::int32_t>(h);
        n += keep(static_cast<std::int32_t>(h)) ? 1 : 0;
      }
    }
    planeStart[kNumPlanes] = n;
    available.assign(static_cast<std::size_t>(n), 1);
  }
};

}  // namespace velobench
