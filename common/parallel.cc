#include "common/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hexbench {

void parallelFor(std::size_t begin, std::size_t end, int threads,
                 const std::function<void(std::size_t index, int slot)>& body) {
  if (end <= begin) return;
  std::atomic<std::size_t> next{begin};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  const auto work = [&](int slot) {
    try {
      for (std::size_t i = next++; i < end; i = next++) body(i, slot);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = end;  // no new index starts
    }
  };
  const int count = int(std::min<std::size_t>(std::size_t(std::max(1, threads)), end - begin));
  std::vector<std::thread> pool;
  for (int slot = 1; slot < count; ++slot) pool.emplace_back(work, slot);
  work(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace hexbench
