#pragma once
// How the workers of a throughput run get their events.
//
//   direct    every worker takes the next index and reads the loaded event in place
//   buffered  the paper's scheme (section 3.1): a refill thread copies batches of events (their
//             raw banks, one contiguous word array with each event's offset as a prefix sum,
//             and the SP times where the event has them)
//             into one of two buffers while the workers consume the other, so that a worker
//             never waits on input; each worker copies its event out of the buffer into its own
//             Event (no allocation once that has grown) and the buffer is refilled when every
//             event of it has been copied out.
//
// A buffer's state is one 64-bit word: generation (32 bits), event count and next index (16
// bits each); a worker claims an index with a compare-and-swap in the generation it expects,
// so a stale worker can never take an event of a later batch.
#include <array>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "harness/EventSource.h"

namespace velobench {

enum class FeedMode { Direct, Buffered };
const char* feedModeName(FeedMode m);  // "direct", "buffered"

class EventFeed {
public:
  // Serves `total` events, cycling over the source's; `batch` events per buffer (<= 65535).
  EventFeed(const EventSource& source, FeedMode mode, std::size_t total, std::size_t batch = 256);
  ~EventFeed();
  EventFeed(const EventFeed&) = delete;
  EventFeed& operator=(const EventFeed&) = delete;

  struct Cursor {  // one per worker
    std::uint64_t generation = 0;
    Event copy;               // buffered mode: the worker's own event
    std::uint64_t stalls = 0; // times it found the next buffer not yet filled
  };
  // The next event and its sequence number in [0, total), or nullptr at the end.
  const Event* next(Cursor& cursor, std::size_t& sequence);

  FeedMode mode() const { return m_mode; }
  std::size_t total() const { return m_total; }

private:
  struct Buffer {
    std::atomic<std::uint64_t> state{0};  // generation << 32 | count << 16 | next
    std::atomic<std::uint32_t> released{0};
    std::vector<std::uint32_t> words;
    std::vector<std::uint32_t> eventWordOffset;  // prefix sum, count + 1
    std::vector<float> times;                    // the SP times of the events that have them
    std::vector<std::uint32_t> eventTimeOffset;  // prefix sum, count + 1 (an event's range empty without)
    std::vector<std::array<std::uint32_t, kNumSensors + 1>> sensorOffset;
    std::vector<std::array<std::uint8_t, kNumSensors>> version;
    std::vector<std::uint64_t> number;
  };
  void refill();
  void fill(Buffer& b, std::uint64_t generation);

  const EventSource& m_source;
  FeedMode m_mode;
  std::size_t m_total, m_batch;
  std::atomic<std::size_t> m_nextDirect{0};
  Buffer m_buffers[2];
  std::atomic<bool> m_stop{false};
  std::thread m_refiller;
};

}  // namespace velobench
