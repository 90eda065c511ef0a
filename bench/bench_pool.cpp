// What a WorkerPool run costs beyond its tasks: 16 busy-wait tasks of a
// given length on 2 threads, with the caller's own work between runs (a
// vector env's Python), per run in microseconds against the ideal of two
// threads sharing the tasks perfectly. Figures, not pass/fail.
// Usage: ndacatch_bench_pool [runs]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "ndacatch/util/worker_pool.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

// Keeps the core busy for `us` microseconds (a tick's stand-in).
void busy(double us) {
  const auto t0 = Clock::now();
  while (us_since(t0) < us) {
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3000;
  const int tasks = 16;
  ndacatch::WorkerPool pool(2);
  std::printf("| task us | between runs us | per run us | ideal us | overhead us |\n|---|---|---|---|---|\n");
  for (double task_us : {0.0, 130.0})
    for (double gap_us : {0.0, 30.0}) {
      const auto t0 = Clock::now();
      for (int r = 0; r < runs; ++r) {
        pool.run(tasks, [&](int) { busy(task_us); });
        busy(gap_us);
      }
      const double per_run = us_since(t0) / runs, ideal = tasks * task_us / 2 + gap_us;
      std::printf("| %.0f | %.0f | %.1f | %.1f | %.1f |\n", task_us, gap_us, per_run, ideal, per_run - ideal);
    }
  return 0;
}
