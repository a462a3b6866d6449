// Independent runs over worker threads. Each task writes only its own result slot and draws
// its own seed, so results do not depend on the number of workers.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace crawlerlab {

// Runs task(i) for i in [0, count) on `jobs` threads (jobs <= 1: inline, in order). The first
// exception thrown by a task is rethrown here after every started task has finished.
inline void parallel_for(int count, int jobs, const std::function<void(int)>& task) {
  if (jobs <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) task(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out tasks
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min(jobs, count); ++t) threads.emplace_back(worker);
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace crawlerlab
