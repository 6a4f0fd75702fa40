#include "sweep/mpi_pool.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <map>
#include <optional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace robosim::sweep {

namespace {

enum Tag { kRequest = 1, kAssign = 2, kResult = 3, kDone = 4 };

bool envAtLeast2(const char* name) {
  const char* v = std::getenv(name);
  return v && std::atol(v) >= 2;
}

void pause() { std::this_thread::sleep_for(std::chrono::microseconds(200)); }

void sendRow(const RunRow& row) {
  const std::string text = rowToJson(row).dump();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
}

RunRow receiveRow(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, probed.MPI_SOURCE, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return rowFromJson(nlohmann::json::parse(text));
}

// Rows the worker threads finished, for the thread that talks MPI.
class RowQueue {
 public:
  void push(RunRow row) {
    std::lock_guard<std::mutex> lock(mutex_);
    rows_.push_back(std::move(row));
  }
  std::deque<RunRow> takeAll() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::deque<RunRow> out;
    out.swap(rows_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::deque<RunRow> rows_;
};

void coordinate(const MpiSession& mpi, long n, int jobs, const PoolCallbacks& cb) {
  std::mutex take_mutex;
  long next = 0;
  // The next run to make, for a thread of this rank or another rank; -1: none left (or stopped).
  const auto take = [&]() -> long {
    std::lock_guard<std::mutex> lock(take_mutex);
    if (cb.stop && cb.stop()) return -1;
    while (next < n && cb.skip && cb.skip(next)) ++next;
    return next < n ? next++ : -1;
  };
  RowQueue finished;
  std::atomic<int> working{jobs};
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) {
    workers.emplace_back([&] {
      for (long i; (i = take()) >= 0;) finished.push(cb.run(i));
      --working;
    });
  }
  int done_ranks = 0;
  // Runs handed to another rank, until its row comes back.
  std::map<long, int> outstanding;
  // Stopped (SIGINT, SIGTERM: mpirun sends it to every rank when one dies): the other ranks are
  // waited for a moment only — a dead one never answers — and what they still owe is reported.
  std::optional<std::chrono::steady_clock::time_point> stopped_at;
  while (working > 0 || done_ranks < mpi.size() - 1) {
    if (!stopped_at && cb.stop && cb.stop()) stopped_at = std::chrono::steady_clock::now();
    if (stopped_at && working == 0 && std::chrono::steady_clock::now() - *stopped_at > std::chrono::milliseconds(300)) break;
    bool busy = false;
    for (RunRow& row : finished.takeAll()) {
      cb.done(row);
      busy = true;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      busy = true;
      if (status.MPI_TAG == kResult) {
        const RunRow row = receiveRow(status);
        outstanding.erase(row.index);
        cb.done(row);
      } else if (status.MPI_TAG == kRequest) {
        MPI_Recv(nullptr, 0, MPI_CHAR, status.MPI_SOURCE, kRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const long i = take();
        if (i >= 0) outstanding[i] = status.MPI_SOURCE;
        MPI_Send(&i, 1, MPI_LONG, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
      } else if (status.MPI_TAG == kDone) {
        MPI_Recv(nullptr, 0, MPI_CHAR, status.MPI_SOURCE, kDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++done_ranks;
      }
    }
    if (!busy) pause();
  }
  for (auto& w : workers) w.join();
  for (RunRow& row : finished.takeAll()) cb.done(row);
  if (!outstanding.empty() && cb.unreturned) {
    std::vector<long> indices;
    for (const auto& [index, rank] : outstanding) indices.push_back(index);
    cb.unreturned(indices);
  }
}

void work(int jobs, const PoolCallbacks& cb) {
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<long> assigned;
  bool no_more = false;
  int idle = jobs;  // threads waiting for a run
  RowQueue finished;
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) {
    workers.emplace_back([&] {
      for (;;) {
        long i = -1;
        {
          std::unique_lock<std::mutex> lock(mutex);
          wake.wait(lock, [&] { return !assigned.empty() || no_more; });
          if (assigned.empty()) return;
          i = assigned.front();
          assigned.pop_front();
        }
        finished.push(cb.run(i));
        std::lock_guard<std::mutex> lock(mutex);
        ++idle;
      }
    });
  }
  for (;;) {
    for (const RunRow& row : finished.takeAll()) sendRow(row);
    bool ask = false;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (no_more) break;
      if (idle > 0) {
        --idle;
        ask = true;
      }
    }
    if (!ask) {
      pause();
      continue;
    }
    MPI_Send(nullptr, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
    long i = -1;
    MPI_Recv(&i, 1, MPI_LONG, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (i < 0) no_more = true;
      else assigned.push_back(i);
    }
    wake.notify_all();
  }
  for (auto& w : workers) w.join();
  for (const RunRow& row : finished.takeAll()) sendRow(row);
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kDone, MPI_COMM_WORLD);
}

}  // namespace

bool startedAsMpiRanks() {
  return envAtLeast2("OMPI_COMM_WORLD_SIZE") || envAtLeast2("PMI_SIZE") || envAtLeast2("PMIX_SIZE") ||
         (std::getenv("SLURM_PROCID") && envAtLeast2("SLURM_NTASKS"));
}

MpiSession::MpiSession(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("the MPI library offers no MPI_THREAD_FUNNELED");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::allAgree(bool ok) const {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

void runOnMpiRanks(const MpiSession& mpi, long n, int jobs, const PoolCallbacks& cb) {
  if (mpi.rank() == 0) coordinate(mpi, n, jobs, cb);
  else work(jobs, cb);
}

}  // namespace robosim::sweep
