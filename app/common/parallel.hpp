#pragma once

// Independent jobs on a few threads: each worker takes the next index in
// order, so early indices finish first (what writers of rows in order want).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace ppfc::app {

// the number of threads for `count` jobs: `jobs`, or every core when 0
inline int worker_count(int jobs, std::size_t count) {
  const int n = jobs > 0 ? jobs : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, std::min<int>(n, static_cast<int>(count)));
}

// body(i) for every i in [0, count), on worker_count(jobs, count) threads;
// body must not throw
inline void parallel_for(std::size_t count, int jobs,
                         const std::function<void(std::size_t)>& body) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i; (i = next++) < count;) body(i);
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < worker_count(jobs, count); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
}

}  // namespace ppfc::app
