#pragma once
// Independent jobs 0..count-1 run by a pool of threads, each taking the next job in order; `job(k)` must do
// its own error handling and locking. Workers 0: one per core. After SIGINT/SIGTERM (core/interrupt.hpp) no
// further job starts; the running ones checkpoint and stop, and the pool then throws Interrupted.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

#include "core/interrupt.hpp"

namespace wallforce {

template <class Job>
void run_job_pool(std::size_t count, std::size_t workers, Job&& job) {
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, count);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (std::size_t k = next++; k < count && !interrupt_signal(); k = next++) job(k);
    });
  for (std::thread& t : pool) t.join();
  throw_if_interrupted("finished runs are kept and interrupted ones checkpointed; the same command continues");
}

}  // namespace wallforce
