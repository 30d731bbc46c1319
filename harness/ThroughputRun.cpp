#include "harness/ThroughputRun.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <x86intrin.h>

#include "harness/Clock.h"

namespace velobench {

ThroughputResult runThroughput(const EventSource& source, const PipelineConfig& config, int threads, std::size_t events) {
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  tbb::enumerable_thread_specific<Reconstruction> recos([&] { return Reconstruction(source.geometry(), config); });
  tbb::enumerable_thread_specific<StageTicks> ticks;
  std::vector<std::uint64_t> done(events);
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), source.size() * std::size_t(threads), [&](std::size_t i) { recos.local().run(source[i]); });
  });
  const std::uint64_t start = __rdtsc();
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, events, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      auto& reco = recos.local();
      auto& t = ticks.local();
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        reco.run(source[i], &t);
        done[i] = __rdtsc();
      }
    });
  });
  ThroughputResult result;
  result.events = events;
  std::uint64_t last = start;
  for (auto d : done) last = d > last ? d : last;
  result.wallSeconds = double(last - start) / tscHz();
  result.rate = middle80Rate(std::move(done), tscHz());
  for (const auto& t : ticks) result.stages += t;
  for (const auto& r : recos) result.bankErrors += r.bankErrors();
  return result;
}

}  // namespace velobench
