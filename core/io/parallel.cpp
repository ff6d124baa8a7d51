#include "core/io/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace whip {

int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

int worker_threads(int requested, long long work) {
  const long long wanted = requested <= 0 ? hardware_threads() : requested;
  return static_cast<int>(std::max(1LL, std::min({wanted, work, static_cast<long long>(max_worker_threads)})));
}

void run_workers(int threads, const JobSource& next, const std::function<void(int, int)>& job) {
  if (threads <= 0) threads = hardware_threads();
  if (threads == 1) {
    for (int i = next(); i >= 0; i = next()) job(0, i);
    return;
  }
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&](int w) {
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) return;
      try {
        const int i = next();
        if (i < 0) return;
        job(w, i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) {
    try {
      pool.emplace_back(worker, t);
    } catch (const std::system_error&) {  // no more threads to be had (a limit, memory): run on those that started
      break;
    }
  }
  if (pool.empty()) worker(0);  // not even one: the calling thread does the work
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

void parallel_for(int n, int threads, const std::function<void(int)>& job) {
  if (n <= 0) return;
  if (threads <= 0) threads = hardware_threads();
  std::atomic<int> counter{0};
  const JobSource next = [&] {
    const int i = counter.fetch_add(1, std::memory_order_relaxed);
    return i < n ? i : -1;
  };
  run_workers(std::min(threads, n), next, [&](int, int i) { job(i); });
}

}  // namespace whip
