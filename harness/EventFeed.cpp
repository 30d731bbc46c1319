#include "harness/EventFeed.h"

#include <algorithm>

namespace velobench {

namespace {
constexpr std::uint64_t pack(std::uint64_t generation, std::uint64_t count, std::uint64_t next) {
  return generation << 32 | count << 16 | next;
}
constexpr std::uint64_t generationOf(std::uint64_t s) { return s >> 32; }
constexpr std::uint64_t countOf(std::uint64_t s) { return (s >> 16) & 0xffff; }
constexpr std::uint64_t nextOf(std::uint64_t s) { return s & 0xffff; }
// Generation 0 means "never filled": the first batch is generation 1.
constexpr std::uint64_t kFirstGeneration = 1;
}  // namespace

const char* feedModeName(FeedMode m) { return m == FeedMode::Direct ? "direct" : "buffered"; }

EventFeed::EventFeed(const EventSource& source, FeedMode mode, std::size_t total, std::size_t batch)
    : m_source(source), m_mode(mode), m_total(total), m_batch(std::clamp<std::size_t>(batch, 1, 0xffff)) {
  if (m_mode == FeedMode::Buffered) {
    fill(m_buffers[kFirstGeneration % 2], kFirstGeneration);  // the first batch is there before the clock starts
    m_refiller = std::thread([this] { refill(); });
  }
}

EventFeed::~EventFeed() {
  m_stop = true;
  for (auto& b : m_buffers) {
    b.released.fetch_add(0x10000);  // wakes a refiller waiting on an unfinished batch
    b.released.notify_all();
  }
  if (m_refiller.joinable()) m_refiller.join();
}

void EventFeed::fill(Buffer& b, std::uint64_t generation) {
  const std::size_t first = (generation - kFirstGeneration) * m_batch;
  const std::size_t count = first >= m_total ? 0 : std::min(m_batch, m_total - first);
  b.words.clear();
  b.eventWordOffset.assign(1, 0);
  b.times.clear();
  b.eventTimeOffset.assign(1, 0);
  b.sensorOffset.resize(count);
  b.number.resize(count);
  b.version.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Event& ev = m_source[first + k];
    b.words.insert(b.words.end(), ev.banks.words.begin(), ev.banks.words.end());
    b.eventWordOffset.push_back(static_cast<std::uint32_t>(b.words.size()));
    b.times.insert(b.times.end(), ev.banks.spTime.begin(), ev.banks.spTime.end());
    b.eventTimeOffset.push_back(static_cast<std::uint32_t>(b.times.size()));
    b.sensorOffset[k] = ev.banks.offset;
    b.number[k] = ev.number;
    b.version[k] = ev.banks.version;
  }
  b.released.store(0, std::memory_order_relaxed);
  b.state.store(pack(generation, count, 0), std::memory_order_release);
  b.state.notify_all();
}

void EventFeed::refill() {
  for (std::uint64_t g = kFirstGeneration + 1; !m_stop; ++g) {
    Buffer& b = m_buffers[g % 2];
    if (g >= kFirstGeneration + 2) {
      // Wait until every event of the batch this buffer holds has been copied out.
      const std::uint64_t held = b.state.load(std::memory_order_acquire);
      for (std::uint32_t r = b.released.load(); r < countOf(held) && !m_stop; r = b.released.load()) b.released.wait(r);
      if (m_stop) return;
    }
    fill(b, g);
    if (countOf(b.state.load()) == 0) return;  // the end marker is published: nothing more to do
  }
}

const Event* EventFeed::next(Cursor& cursor, std::size_t& sequence) {
  if (m_mode == FeedMode::Direct) {
    sequence = m_nextDirect.fetch_add(1, std::memory_order_relaxed);
    return sequence < m_total ? &m_source[sequence] : nullptr;
  }
  if (cursor.generation == 0) cursor.generation = kFirstGeneration;
  for (;;) {
    Buffer& b = m_buffers[cursor.generation % 2];
    std::uint64_t s = b.state.load(std::memory_order_acquire);
    const std::uint64_t g = generationOf(s);
    if (g < cursor.generation) {  // not filled yet
      ++cursor.stalls;
      b.state.wait(s, std::memory_order_acquire);
      continue;
    }
    if (g > cursor.generation) {  // this batch was consumed while the worker was away
      ++cursor.generation;
      continue;
    }
    const std::uint64_t count = countOf(s), index = nextOf(s);
    if (count == 0) return nullptr;  // end marker
    if (index >= count) {
      ++cursor.generation;
      continue;
    }
    if (!b.state.compare_exchange_weak(s, s + 1, std::memory_order_acq_rel)) continue;
    RawBanks& banks = cursor.copy.banks;
    banks.offset = b.sensorOffset[index];
    banks.version = b.version[index];
    banks.words.assign(b.words.begin() + b.eventWordOffset[index], b.words.begin() + b.eventWordOffset[index + 1]);
    // The times too, or the timed tracking would run untimed on the buffered source.
    banks.spTime.assign(b.times.begin() + b.eventTimeOffset[index], b.times.begin() + b.eventTimeOffset[index + 1]);
    cursor.copy.number = b.number[index];
    sequence = (g - kFirstGeneration) * m_batch + index;
    if (b.released.fetch_add(1, std::memory_order_acq_rel) + 1 == count) b.released.notify_all();
    return &cursor.copy;
  }
}

}  // namespace velobench
