#include "events/TruthLinks.h"

#include <algorithm>

namespace velobench {

std::int32_t mcClusterOfChannel(const Truth& truth, std::uint32_t channel) {
  const auto& links = truth.pixelLinks;
  auto it = std::lower_bound(links.begin(), links.end(), channel,
                             [](const PixelLink& l, std::uint32_t c) { return l.channel < c; });
  return (it != links.end() && it->channel == channel) ? static_cast<std::int32_t>(it->mcCluster) : kNoMcCluster;
}

}  // namespace velobench
