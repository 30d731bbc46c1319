#include "reco/SeedAcceptance.h"

#include <algorithm>

namespace velobench {

void acceptSeedsBestFirst(PlaneHits& p0, PlaneHits& p1, PlaneHits& p2, SeedChoices& c) {
  c.order.clear();
  for (int i = 0; i < p1.n; ++i) {
    c.accepted[i] = 0;
    if (c.scatter[i] < kNoSeedScatter) c.order.push_back(i);
  }
  std::sort(c.order.begin(), c.order.end(), [&](std::int32_t a, std::int32_t b) {
    return c.scatter[a] != c.scatter[b] ? c.scatter[a] < c.scatter[b] : a < b;
  });
  for (const std::int32_t i : c.order) {
    const std::int32_t a = c.p0[i], b = c.p2[i];
    if (p0.used[a] || p2.used[b]) continue;
    p0.used[a] = p2.used[b] = p1.used[i] = 1;
    c.accepted[i] = 1;
  }
}

}  // namespace velobench
