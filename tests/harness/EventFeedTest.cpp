// The event feeds: every sequence number served exactly once, each event the one the source
// holds at that position, with batches that do not divide the total and several workers.
#include "harness/EventFeed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <thread>

#include "tests/TestData.h"
#include "reco/Gec.h"

using namespace velobench;

namespace {
// The count words' times are NaN: equal where both are.
bool sameTimes(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

const EventSource& bundled() {
  static const EventSource source(test::dataPath("minbias.vpev"), test::dataPath("velo_geometry.bin"), GecConfig{});
  return source;
}

// A real Upgrade 2 event cut to every 20th particle, with its hit times (tests/events/data).
const EventSource& timed() {
  static const EventSource source(test::testFilePath("upgrade2-event0-every20th-particle.json"), test::dataPath("velo_geometry.bin"), GecConfig{});
  return source;
}

void checkFeed(FeedMode mode, std::size_t total, std::size_t batch, int workers, const EventSource& source = bundled()) {
  EventFeed feed(source, mode, total, batch);
  std::vector<int> served(total, 0);
  std::mutex m;
  std::vector<std::string> errors;
  std::vector<std::thread> threads;
  for (int w = 0; w < workers; ++w)
    threads.emplace_back([&] {
      EventFeed::Cursor cursor;
      std::size_t seq = 0;
      while (const Event* ev = feed.next(cursor, seq)) {
        const Event& want = source[seq];
        std::lock_guard lock(m);
        if (seq >= total) {
          errors.push_back("sequence out of range");
          continue;
        }
        ++served[seq];
        if (ev->number != want.number || ev->banks.words != want.banks.words || ev->banks.offset != want.banks.offset ||
            ev->banks.version != want.banks.version || !sameTimes(ev->banks.spTime, want.banks.spTime))
          errors.push_back("event " + std::to_string(seq) + " differs from the source's");
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_TRUE(errors.empty()) << errors.front();
  for (std::size_t i = 0; i < total; ++i) ASSERT_EQ(served[i], 1) << "sequence " << i << " in " << feedModeName(mode);
}
}  // namespace

TEST(EventFeed, DirectServesEveryEventOnce) { checkFeed(FeedMode::Direct, 1000, 256, 3); }

TEST(EventFeed, BufferedServesEveryEventOnce) {
  checkFeed(FeedMode::Buffered, 1000, 256, 1);
  checkFeed(FeedMode::Buffered, 1000, 7, 4);    // many refills, a last partial batch
  checkFeed(FeedMode::Buffered, 5, 256, 2);     // fewer events than one batch
  checkFeed(FeedMode::Buffered, 512, 256, 3);   // an exact multiple
}

// The SP times travel with the banks in both modes (the timed tracking reads them).
TEST(EventFeed, TimedEventsKeepTheirTimes) {
  ASSERT_TRUE(timed().allHaveTimes());
  ASSERT_FALSE(timed()[0].banks.spTime.empty());
  checkFeed(FeedMode::Direct, 20, 4, 2, timed());
  checkFeed(FeedMode::Buffered, 20, 4, 2, timed());
  checkFeed(FeedMode::Buffered, 3, 256, 1, timed());
}

TEST(EventFeed, NothingToServe) {
  EventFeed feed(bundled(), FeedMode::Buffered, 0, 16);
  EventFeed::Cursor c;
  std::size_t seq = 0;
  EXPECT_EQ(feed.next(c, seq), nullptr);
}
