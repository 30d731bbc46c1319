// Super-pixel banks through clustering, tracking and the fit, on a backend and tracker chosen by
// the input. Layout: byte 0 picks the backend (of those this CPU runs), byte 1 the tracker (bits
// 0-1), the candidate count (bits 2-5), the window search on every plane (bit 6) and SP times
// (bit 7: each SP word's top byte as a time of 0 to 1 ns, so the 4D tracking runs), then chunks of
// [sensor byte][word count byte][words, little-endian], the first word of a chunk being the
// bank's SP count as a decoder reads it (so it may lie).
// Seeds: the banks of real events (data/minbias.vpev), one sensor's bank per chunk.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "events/Geometry.h"
#include "fuzz/FuzzInput.h"
#include "kernels/CandidateCounts.h"
#include "reco/Pipeline.h"

namespace {
using namespace velobench;

std::vector<Backend> runnableBackends() {
  std::vector<Backend> out;
  for (Backend b : kAllBackends)
    if (cpuSupports(b)) out.push_back(b);
  return out;
}

Event eventFromChunks(const std::uint8_t* data, std::size_t size, bool timed) {
  std::array<std::vector<std::uint32_t>, kNumSensors> perSensor;
  std::size_t pos = 0;
  while (pos + 2 <= size) {
    const int sensor = data[pos] % kNumSensors;
    const std::size_t words = std::min<std::size_t>(data[pos + 1], (size - pos - 2) / 4);
    pos += 2;
    for (std::size_t w = 0; w < words; ++w, pos += 4) {
      std::uint32_t v;
      std::memcpy(&v, data + pos, 4);
      perSensor[sensor].push_back(v);
    }
  }
  Event ev;
  for (int s = 0; s < kNumSensors; ++s) {
    ev.banks.offset[s] = static_cast<std::uint32_t>(ev.banks.words.size());
    ev.banks.version[s] = 2;
    ev.banks.words.insert(ev.banks.words.end(), perSensor[s].begin(), perSensor[s].end());
  }
  ev.banks.offset[kNumSensors] = static_cast<std::uint32_t>(ev.banks.words.size());
  if (timed) {
    ev.banks.spTime.resize(ev.banks.words.size());
    for (int s = 0; s < kNumSensors; ++s)
      for (auto k = ev.banks.offset[s]; k < ev.banks.offset[s + 1]; ++k)
        ev.banks.spTime[k] = k == ev.banks.offset[s] ? std::numeric_limits<float>::quiet_NaN() : float(ev.banks.words[k] >> 24) * (1.f / 255.f);
  }
  return ev;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const VeloGeometry geometry = VeloGeometry::load(fuzz::dataPath("velo_geometry.bin"));
  static const std::vector<Backend> backends = runnableBackends();
  static constexpr Tracker trackers[] = {Tracker::Simd, Tracker::SbpFast, Tracker::SbpBest};
  // One Reconstruction per (backend, tracker, N), kept: the product reuses its buffers per event.
  static std::vector<std::unique_ptr<Reconstruction>> cache(backends.size() * 3 * kCandidateCounts.size() * 2);
  if (size < 2) return 0;
  const std::size_t b = data[0] % backends.size();
  const std::size_t t = (data[1] & 3) % 3;
  const std::size_t n = ((data[1] >> 2) & 15) % kCandidateCounts.size();
  const std::size_t windowed = (data[1] >> 6) & 1;
  auto& reco = cache[((b * 3 + t) * kCandidateCounts.size() + n) * 2 + windowed];
  if (!reco) {
    PipelineConfig config;
    config.backend = backends[b];
    config.tracker = trackers[t];
    config.candidates = kCandidateCounts[n];
    applyTrackerConfiguration(config.tracker, config.params);
    if (windowed) {
      config.params.search = Search::Window;
      config.params.windowMinHits = 0;  // every plane, however few its hits
    }
    reco = std::make_unique<Reconstruction>(geometry, config);
  }
  const Event ev = eventFromChunks(data + 2, size - 2, (data[1] >> 7) & 1);
  reco->run(ev);
  for (const auto& track : reco->fitted())
    if (!(track.chi2 >= 0)) __builtin_trap();  // NaN or negative: the fit broke
  return 0;
}
