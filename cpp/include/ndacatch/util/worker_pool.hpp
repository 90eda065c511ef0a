// A fixed pool of threads that runs one indexed loop at a time: run(n, task)
// calls task(0) ... task(n - 1) on the pool and the calling thread, each index
// once, and returns when all are done. For batches of independent work (the
// trials of a TrialBatch) stepped many times a second: the threads are started
// once and wait between runs, spinning for a moment before they sleep (a
// sleeping thread takes tens of microseconds to wake, and runs come ~1 ms
// apart).
#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ndacatch {

class WorkerPool {
 public:
  // `threads` >= 1 in all, the calling thread among them (1: no helper thread).
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Indices are handed out one at a time, so uneven tasks balance. The first
  // exception a task throws is rethrown here, after every index has run.
  void run(int n, const std::function<void(int)>& task);
  int threads() const { return static_cast<int>(helpers_.size()) + 1; }

 private:
  void serve();  // a helper's life: wait for a run, drain it, report
  void drain();  // take indices until none is left

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(int)>* task_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  std::atomic<int> busy_{0};         // helpers still draining this run
  std::atomic<long> generation_{0};  // one per run
  std::atomic<bool> stop_{false};
  std::exception_ptr error_;
};

}  // namespace ndacatch
