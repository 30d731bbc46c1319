// The hot path allocates nothing once its buffers have grown: every heap allocation of the
// process is counted (global operator new replaced), and a second pass of the full
// reconstruction over the bundled events, on every backend this CPU runs, must make none.
// Its own executable, so that the counting new stays out of the other tests.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "events/EventFile.h"
#include "reco/Pipeline.h"
#include "tests/TestData.h"

namespace {
std::atomic<std::size_t> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

int main() {
  using namespace velobench;
  const std::string geometryPath = test::dataPath("velo_geometry.bin");
  const VeloGeometry geometry = VeloGeometry::load(geometryPath);
  const auto events = loadEvents(test::dataPath("bsphiphi.vpev"), geometryPath, 50);
  int failures = 0;
  for (Backend b : kAllBackends) {
    if (!cpuSupports(b)) {
      std::printf("%-7s skipped: not supported by this CPU\n", backendName(b));
      continue;
    }
    for (HitSource source : {HitSource::Raw, HitSource::Mc}) {
      PipelineConfig config;
      config.backend = b;
      config.hits = source;
      Reconstruction reco(geometry, config);
      for (const auto& ev : events) reco.run(ev);  // warm-up: the buffers grow to the largest event
      const std::size_t before = g_allocations.load();
      std::size_t tracks = 0;
      for (const auto& ev : events) {
        reco.run(ev);
        tracks += reco.tracks().size();
      }
      const std::size_t made = g_allocations.load() - before;
      std::printf("%-7s %-3s: %zu allocations in a pass of %zu events (%zu tracks)\n", backendName(b), source == HitSource::Raw ? "raw" : "mc",
                  made, events.size(), tracks);
      if (made != 0 || tracks == 0) ++failures;
    }
  }
  if (failures) std::printf("FAILED: the hot path allocated after warm-up (or found no tracks)\n");
  return failures ? 1 : 0;
}
