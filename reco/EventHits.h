#pragma once
// Hits of one event as SoA, ordered by plane: plane p holds [planePrefix[p], planePrefix[p+1]).
// Positions in mm (LHCb global frame), phi in rad from the fast atan2. `id` is what the hit
// is known by outside the pipeline: the LHCb channel id of a cluster made from raw banks, or
// the MC cluster index when tracking the clusters of a JSON event directly. Where the input has
// hit times (the Upgrade 2 sample), `t` holds them in ns (reco/TrackTime.h compares them).
#include <array>
#include <cstdint>
#include <vector>

#include "events/Geometry.h"

namespace velobench {

struct EventHits {
  std::array<std::uint32_t, kNumPlanes + 1> planePrefix{};
  std::vector<float> x, y, z, phi;
  std::vector<float> t;  // ns, empty when the input has no times
  std::vector<std::int32_t> id;
  std::vector<std::uint8_t> module;  // 0..51

  std::size_t size() const { return x.size(); }
  void clear() {
    planePrefix.fill(0);
    x.clear();
    y.clear();
    z.clear();
    phi.clear();
    t.clear();
    id.clear();
    module.clear();
  }
  void push(float hx, float hy, float hz, std::int32_t hid, int hmodule) {
    x.push_back(hx);
    y.push_back(hy);
    z.push_back(hz);
    id.push_back(hid);
    module.push_back(static_cast<std::uint8_t>(hmodule));
  }
  bool hasTimes() const { return !t.empty(); }
};

}  // namespace velobench
