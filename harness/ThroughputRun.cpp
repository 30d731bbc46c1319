#include "harness/ThroughputRun.h"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <x86intrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#include "events/Error.h"
#include "harness/Clock.h"
#include "topology/Binding.h"

namespace velobench {

namespace {

// Spins (yielding) until `count` reaches `target`. oneTBB gives every arena enough workers for
// its tasks here (the global limit is the plan's thread count), but a plan it could not serve
// would wait forever: that is an error, after a generous timeout.
void awaitCount(const std::atomic<int>& count, int target, const char* what) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count.load(std::memory_order_acquire) < target) {
    if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error(std::string("oneTBB did not start every worker: ") + what);
    std::this_thread::yield();
  }
}

struct Slot {
  const WorkerPlacement* placement = nullptr;
  std::optional<Reconstruction> reco;
  std::unique_ptr<ThreadCounters> counters;
  EventFeed::Cursor cursor;
  StageTicks ticks;
  WorkerReport report;
  std::thread::id thread;
  std::exception_ptr error;  // what stopped this worker (rethrown as it was)
};

}  // namespace

ThroughputResult runThroughput(const EventSource& source, const PipelineConfig& config, const ThroughputSpec& spec) {
  const int threads = spec.placement.threads();
  if (threads < 1) throw std::invalid_argument("runThroughput: a placement without workers");
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  std::vector<Slot> slots(static_cast<std::size_t>(threads));
  std::vector<std::pair<std::size_t, std::size_t>> arenaSlots;  // [first, end) per arena
  {
    std::size_t k = 0;
    for (const auto& a : spec.placement.arenas) {
      arenaSlots.emplace_back(k, k + a.workers.size());
      for (const auto& w : a.workers) slots[k++].placement = &w;
    }
  }
  std::vector<std::uint64_t> done(spec.events, 0), eventTicks(spec.instrumented ? spec.events : 0, 0);
  const int maxCpu = static_cast<int>(std::thread::hardware_concurrency()) + 64;
  EventFeed feed(source, spec.feed, spec.events);
  std::atomic<int> warm{0}, finished{0};
  std::atomic<bool> go{false};
  std::uint64_t startTick = 0;

  const auto work = [&](Slot& s) {
    try {
      s.thread = std::this_thread::get_id();
      bindThisThread(s.placement->cpus);
      s.report.boundTo = thisThreadBinding();
      s.reco.emplace(source.geometry(), config);
      if (spec.instrumented && spec.counters) s.counters = std::make_unique<ThreadCounters>(*spec.counters);
      for (std::size_t i = 0; i < source.size(); ++i) s.reco->run(source[i]);
    } catch (...) {
      s.error = std::current_exception();
    }
    warm.fetch_add(1, std::memory_order_acq_rel);
    while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
    if (s.error) {
      finished.fetch_add(1);
      return;
    }
    try {
      std::vector<char> seen(static_cast<std::size_t>(maxCpu), 0);
      if (s.counters) s.counters->start();
      std::size_t sequence = 0;
      std::size_t n = 0;
      while (const Event* ev = feed.next(s.cursor, sequence)) {
        if (sequence == spec.failAtEvent) throw std::runtime_error("injected fault at event " + std::to_string(sequence) + " (VELOBENCH_FAULT_AT_EVENT)");
        if (spec.instrumented) {
          const std::uint64_t t0 = __rdtsc();
          s.reco->run(*ev, &s.ticks);
          const std::uint64_t t1 = __rdtsc();
          done[sequence] = t1;
          eventTicks[sequence] = t1 - t0;
          if ((n & 15) == 0) {
            const int cpu = currentCpu();
            if (cpu >= 0 && cpu < maxCpu) seen[static_cast<std::size_t>(cpu)] = 1;
          }
        } else {
          s.reco->run(*ev);
          done[sequence] = __rdtsc();
        }
        s.report.tracks += s.reco->tracks().size();
        ++n;
      }
      if (s.counters) s.counters->stop();
      s.report.events = n;
      s.report.stalls = s.cursor.stalls;
      for (int c = 0; c < maxCpu; ++c)
        if (seen[static_cast<std::size_t>(c)]) s.report.cpusSeen.push_back(c);
    } catch (...) {  // a worker that throws stops; the others finish, and the run reports it
      s.error = std::current_exception();
    }
    finished.fetch_add(1, std::memory_order_acq_rel);
  };

  // One external thread per arena enters it; the arena's other slots go to oneTBB workers.
  std::vector<std::unique_ptr<tbb::task_arena>> arenas;
  for (const auto& [first, end] : arenaSlots) arenas.push_back(std::make_unique<tbb::task_arena>(static_cast<int>(end - first), 1));
  std::vector<std::thread> entrants;
  for (std::size_t a = 0; a < arenas.size(); ++a)
    entrants.emplace_back([&, a] {
      arenas[a]->execute([&] {
        tbb::task_group group;
        for (std::size_t k = arenaSlots[a].first; k < arenaSlots[a].second; ++k) group.run([&, k] { work(slots[k]); });
        group.wait();
      });
    });
  std::string failure;
  try {
    awaitCount(warm, threads, "warm-up");
    if (spec.beforeStart) spec.beforeStart();
  } catch (const std::exception& e) {
    failure = e.what();
  }
  startTick = __rdtsc();
  go.store(true, std::memory_order_release);
  for (auto& t : entrants) t.join();
  if (!failure.empty()) throw std::runtime_error(failure);
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (!slots[k].error) continue;
    try {
      std::rethrow_exception(slots[k].error);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      std::string cpus;
      for (int c : slots[k].placement->cpus) cpus += (cpus.empty() ? "" : ",") + std::to_string(c);
      throw std::runtime_error("worker " + std::to_string(k) + " (CPUs " + (cpus.empty() ? "unbound" : cpus) + "): " + e.what());
    }
  }

  ThroughputResult result;
  result.events = spec.events;
  result.startTick = startTick;
  std::sort(done.begin(), done.end());
  result.doneTicks = done;
  result.wallSeconds = done.empty() ? 0 : double(done.back() - startTick) / tscHz();
  result.rate = middle80Rate(std::move(done), tscHz());
  if (spec.instrumented) {
    std::vector<double> us;
    us.reserve(eventTicks.size());
    for (auto t : eventTicks) us.push_back(double(t) * 1e6 / tscHz());
    result.eventMicroseconds = describe(std::move(us));
  }
  std::set<std::thread::id> used;
  if (spec.counters) result.counterSums.assign(spec.counters->counters().size(), 0);
  for (auto& s : slots) {
    result.stages += s.ticks;
    result.bankErrors += s.reco->bankErrors();
    result.tracks += s.report.tracks;
    result.workers.push_back(std::move(s.report));
    if (result.workers.back().events) used.insert(s.thread);
    if (s.counters)
      for (std::size_t i = 0; i < result.counterSums.size(); ++i) result.counterSums[i] += s.counters->values()[i];
  }
  result.workerThreadsUsed = static_cast<int>(used.size());
  return result;
}

std::uint64_t expectedTracks(const std::vector<std::uint32_t>& tracksPerEvent, std::size_t total) {
  const std::size_t n = tracksPerEvent.size();
  if (n == 0) return 0;
  std::uint64_t all = 0, head = 0;
  for (std::size_t i = 0; i < n; ++i) {
    all += tracksPerEvent[i];
    if (i < total % n) head += tracksPerEvent[i];
  }
  return std::uint64_t(total / n) * all + head;
}

void checkTimedTracks(std::uint64_t timed, std::uint64_t expected, const std::string& what) {
  if (timed != expected)
    throw std::runtime_error(what + ": the timed events gave " + std::to_string(timed) + " tracks where the same events gave " +
                             std::to_string(expected) + " in the physics pass (what was timed is not what was validated)");
}

}  // namespace velobench
