// The queue between pipeline stages: never grows past its capacity, drops the oldest frame
// (live) or makes the producer wait (files), and close() releases everyone.
#include "core/clone/bounded_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace fc {
namespace {

TEST(BoundedQueue, DropOldestKeepsTheNewestAndCountsTheDrops) {
  BoundedQueue<int> q(2, QueuePolicy::DropOldest);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.dropped(), 3);
  EXPECT_EQ(*q.pop(), 3);
  EXPECT_EQ(*q.pop(), 4);
}

TEST(BoundedQueue, BlockMakesTheProducerWaitForTheConsumer) {
  BoundedQueue<int> q(1, QueuePolicy::Block);
  std::atomic<int> pushed{0};
  std::thread producer([&] {
    for (int i = 0; i < 3; ++i) {
      q.push(i);
      ++pushed;
    }
  });
  // The producer cannot get more than capacity + 1 items "in flight" (one in the queue, one
  // waiting) until we pop.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(pushed.load(), 1);
  EXPECT_EQ(*q.pop(), 0);
  EXPECT_EQ(*q.pop(), 1);
  EXPECT_EQ(*q.pop(), 2);
  producer.join();
  EXPECT_EQ(q.dropped(), 0);
}

TEST(BoundedQueue, CloseWakesAWaitingConsumerAndRefusesPushes) {
  BoundedQueue<int> q(2, QueuePolicy::Block);
  std::optional<int> got = 42;
  std::thread consumer([&] { got = q.pop(); });
  q.close();
  consumer.join();
  EXPECT_FALSE(got.has_value());
  EXPECT_FALSE(q.push(1));
  EXPECT_TRUE(q.closedAndEmpty());
}

TEST(BoundedQueue, ClosedQueueStillDrainsWhatItHolds) {
  BoundedQueue<int> q(3, QueuePolicy::DropOldest);
  q.push(7);
  q.close();
  EXPECT_EQ(*q.pop(), 7);
  EXPECT_FALSE(q.popFor(std::chrono::milliseconds(1)).has_value());
}

}  // namespace
}  // namespace fc
