#include "sweep/thread_pool.h"

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace robosim::sweep {

void runOnThreads(long first, long end, int jobs, const PoolCallbacks& cb) {
  std::atomic<long> next{first};
  std::mutex done_mutex;
  const auto work = [&] {
    for (;;) {
      if (cb.stop && cb.stop()) return;
      const long i = next.fetch_add(1);
      if (i >= end) return;
      {
        std::lock_guard<std::mutex> lock(done_mutex);  // skip reads what done writes
        if (cb.skip && cb.skip(i)) continue;
      }
      const RunRow row = cb.run(i);
      std::lock_guard<std::mutex> lock(done_mutex);
      cb.done(row);
    }
  };
  if (jobs <= 1) {
    work();
    return;
  }
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(work);
  for (auto& w : workers) w.join();
}

}  // namespace robosim::sweep
