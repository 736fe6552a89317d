#pragma once
// The queue between two pipeline stages. Bounded, because an unbounded queue in front of a
// slow stage turns into latency: with DropOldest a full queue discards its oldest item (a
// live camera wants the newest face, not a backlog); with Block the producer waits (a video
// file being converted wants every frame). std::deque + a mutex: the stages exchange a few
// frames per second-tick, far from where a lock-free queue would pay for itself.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

namespace fc {

enum class QueuePolicy { DropOldest, Block };

template <class T>
class BoundedQueue {
 public:
  BoundedQueue(size_t capacity, QueuePolicy policy) : capacity_(capacity ? capacity : 1), policy_(policy) {}

  // False when the queue is closed (the item is discarded).
  bool push(T item) {
    std::unique_lock<std::mutex> lock(m_);
    if (policy_ == QueuePolicy::Block) notFull_.wait(lock, [&] { return closed_ || q_.size() < capacity_; });
    if (closed_) return false;
    if (q_.size() >= capacity_) {
      q_.pop_front();
      ++dropped_;
    }
    q_.push_back(std::move(item));
    notEmpty_.notify_one();
    return true;
  }

  // Waits for an item; nothing once the queue is closed and drained.
  std::optional<T> pop() {
    std::unique_lock<std::mutex> lock(m_);
    notEmpty_.wait(lock, [&] { return closed_ || !q_.empty(); });
    return takeLocked();
  }

  // As pop(), but gives up after `timeout` (nothing then, even if not closed).
  std::optional<T> popFor(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m_);
    notEmpty_.wait_for(lock, timeout, [&] { return closed_ || !q_.empty(); });
    return takeLocked();
  }

  // No more pushes; pops drain what is left. Wakes every waiter.
  void close() {
    std::lock_guard<std::mutex> lock(m_);
    closed_ = true;
    notEmpty_.notify_all();
    notFull_.notify_all();
  }
  bool closedAndEmpty() const {
    std::lock_guard<std::mutex> lock(m_);
    return closed_ && q_.empty();
  }
  size_t size() const {
    std::lock_guard<std::mutex> lock(m_);
    return q_.size();
  }
  size_t capacity() const { return capacity_; }
  long dropped() const {
    std::lock_guard<std::mutex> lock(m_);
    return dropped_;
  }

 private:
  std::optional<T> takeLocked() {
    if (q_.empty()) return std::nullopt;
    T item = std::move(q_.front());
    q_.pop_front();
    notFull_.notify_one();
    return item;
  }

  const size_t capacity_;
  const QueuePolicy policy_;
  mutable std::mutex m_;
  std::condition_variable notEmpty_, notFull_;
  std::deque<T> q_;
  bool closed_ = false;
  long dropped_ = 0;
};

}  // namespace fc
