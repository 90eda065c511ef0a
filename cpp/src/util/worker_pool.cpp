#include "ndacatch/util/worker_pool.hpp"

#include <chrono>
#include <stdexcept>
#include <string>
#include <utility>

namespace ndacatch {

namespace {

// Polls `done` for up to `us` microseconds, yielding the core between polls
// (a wake through the condition variable costs 30-80 us here); the
// mutex-guarded wait that follows is the real one.
template <class F>
void spin_until(F&& done, double us) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!done() && std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() < us)
    std::this_thread::yield();
}

// Long enough to bridge the caller's work between two runs (a vector env's Python, ~30 us).
constexpr double kSpinUs = 100.0;

}  // namespace

WorkerPool::WorkerPool(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  for (int k = 1; k < threads; ++k) helpers_.emplace_back([this] { serve(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) t.join();
}

void WorkerPool::run(int n, const std::function<void(int)>& task) {
  if (n < 0) throw std::invalid_argument("n must be >= 0, got " + std::to_string(n));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    n_ = n;
    next_ = 0;
    busy_ = static_cast<int>(helpers_.size());
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  drain();
  spin_until([this] { return busy_ == 0; }, kSpinUs);
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return busy_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerPool::serve() {
  long seen = 0;
  for (;;) {
    spin_until([&] { return stop_ || generation_ != seen; }, kSpinUs);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain();
    std::lock_guard<std::mutex> lock(mutex_);
    if (--busy_ == 0) finished_.notify_one();
  }
}

void WorkerPool::drain() {
  for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) {
    try {
      (*task_)(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace ndacatch
