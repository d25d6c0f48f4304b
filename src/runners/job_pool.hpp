#pragma once
// Independent jobs 0..count-1 run by a pool of threads, each taking the next job in order; `job(k)` must do
// its own error handling and locking. Workers 0: one per core.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace wallforce {

template <class Job>
void run_job_pool(std::size_t count, std::size_t workers, Job&& job) {
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, count);
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (std::size_t k = next++; k < count; k = next++) job(k);
    });
  for (std::thread& t : pool) t.join();
}

}  // namespace wallforce
